#pragma once
/**
 * @file contact_chunk.h
 * @brief A block of closed contacts as structure-of-arrays, so that the contact laws run over
 * many contacts at once in vector registers (docs/code-structure.md section 4).
 *
 * In a contact-dense bed (a fill at rest or riding along) the laws' arithmetic decides the cost
 * of a step. Written per contact, each contact is one long chain of dependent square roots and
 * divisions with data-dependent branches (stick or slip), and the processor waits on it. The
 * contact loops therefore work in three stages per chunk: gather the contacts' geometry into a
 * ContactChunk (scalar), run the law over all lanes (dem/contact_kernels.h, branch-free and
 * vectorised), then scatter forces, torques, ledger work and history back (scalar, in the
 * original contact order, so the sums come out bit for bit as before).
 */
#include <cstddef>
#include <cstdint>

namespace pdamp::dem
{
  /** @brief Up to N closed contacts; lane k of every array belongs to one contact. */
  struct ContactChunk
  {
    /// Lanes per chunk: 64 contacts keep the chunk (~26 kB) in the L1 cache.
    static constexpr std::size_t N = 64;

    // Particle-particle geometry gathered by the pair loop, input of pair_kinematics().
    alignas(64) double d[3][N];     ///< x_i - x_j [m]
    alignas(64) double r2[N];       ///< |d|^2 [m^2]
    alignas(64) double v_rel[3][N]; ///< v_i - v_j (half-step velocities) [m/s]
    alignas(64) double spin[3][N];  ///< R_i omega_i + R_j omega_j [m/s]
    alignas(64) double reach[N];    ///< R_i + R_j [m]

    // PairKinematics of each lane, the laws' input (same frames and meaning).
    alignas(64) double overlap[N];   ///< alpha > 0 [m]
    alignas(64) double v_n[N];       ///< normal relative velocity [m/s]
    alignas(64) double R_star[N];    ///< effective radius [m]
    alignas(64) double m_star[N];    ///< effective mass [kg]
    alignas(64) double normal[3][N]; ///< unit normal [-]
    alignas(64) double v_t[3][N];    ///< tangential contact-point velocity [m/s]

    /// Law history of each lane: slots 0-2 belong to the normal part, 3-5 to the tangential part
    /// (each part's load_state / store_state says what it keeps where).
    alignas(64) double state[6][N];

    // The law's output.
    alignas(64) double f_n[N];    ///< normal force [N]
    alignas(64) double eta_n[N];  ///< normal damping coefficient, for the tangential part [N s/m]
    alignas(64) double f_t[3][N]; ///< tangential force [N]

    // Particle-particle ledger: the trace of the previous step (zero where the contact was open)
    // gathered by the pair loop, and what pair_results() forms from it and the law's output.
    alignas(64) double prev_force[3][N];  ///< force on i at the previous step [N]
    alignas(64) double prev_normal[3][N]; ///< unit normal there [-]
    alignas(64) double prev_f_n[N];       ///< its normal component [N]
    alignas(64) double was_touching[N];   ///< 1 if the contact was closed at the previous step, else 0
    alignas(64) double force[3][N];       ///< f = f_n n + f_t on i (eq. 2) [N]
    alignas(64) double n_cross_f_t[3][N]; ///< n x f_t (the spins get -R n x f_t) [N]
    alignas(64) double work_normal[N];    ///< half the trapezoid of the normal force's work this step [J]
    alignas(64) double work_tangential[N]; ///< the same of the tangential force (spin included) [J]

    /// Contacts of the chunk's stretch of busy rows in their original order: row[e] and the lane
    /// it fills, or -1 for a row whose contact opened this step (no lane, its state is dropped).
    std::uint32_t row[N];
    std::int32_t  lane[N];
  };
} // namespace pdamp::dem
