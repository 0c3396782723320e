#pragma once
/**
 * @file contact_kernels.h
 * @brief The vectorised stages of the contact loops (dem/contact_chunk.h): the particle-particle
 * kinematics and each contact law, over the lanes of a chunk. Their own translation unit
 * (dem/contact_kernels.cc) compiles each twice, generic and AVX2 (dem/kernel_clones.h); the
 * arithmetic is the per-contact laws' own (the same inline functions), so every lane gives the
 * bits that ContactLaw::force gives for that contact.
 */
#include <cstddef>

namespace pdamp::dem
{
  struct ContactChunk;
  class HertzTsujiNormal;
  class MindlinTangential;
  class OlsonViscoelasticNormal;
  class CoulombSliding;

  /**
   * @brief Lanes 0..n-1: from d, r2, v_rel, spin and reach, the unit normal n = d/|d|, the
   * overlap reach - |d| (eq. 1), v_n = v_rel.n and v_t = v_rel - v_n n + n x spin (the
   * contact-point velocity, spin included; docs/design.md section 2).
   */
  void pair_kinematics(ContactChunk& c, std::size_t n) noexcept;

  /**
   * @brief Lanes 0..n-1 of a particle-particle chunk after the law: the force on i
   * f = f_n n + f_t (eq. 2), n x f_t, and the ledger's trapezoidal work of the step (the current
   * force over the step's contact-point displacement dt v_rel, dt spin, plus the previous force's
   * half where the contact was closed; ContactWorkSum::closed), halved as it is booked.
   * @param[in] dt time step [s]
   */
  void pair_results(ContactChunk& c, std::size_t n, double dt) noexcept;

  /** @brief `hertz-mindlin` over lanes 0..n-1 (ContactLaw::force_chunk). */
  void chunk_forces(const HertzTsujiNormal& normal, const MindlinTangential& tangential, ContactChunk& c,
                    std::size_t n) noexcept;

  /** @brief `olson` over lanes 0..n-1 (ContactLaw::force_chunk). */
  void chunk_forces(const OlsonViscoelasticNormal& normal, const CoulombSliding& tangential, ContactChunk& c,
                    std::size_t n) noexcept;
} // namespace pdamp::dem
