#pragma once
/**
 * @file harmonic_fit.h
 * @brief Least-squares first-harmonic fit x(t) ~ c + a cos(Omega t) + b sin(Omega t) of a sampled
 * signal (docs/design.md section 5), accumulated sample by sample through the 3 x 3 normal
 * equations, so nothing is stored. A pure helper (no structure, no parameters): the coupling may
 * move it.
 *
 * Reported as x ~ c + A sin(Omega t + phi): A = sqrt(a^2 + b^2), phi = atan2(a, b), i.e. the
 * phase relative to a drive F sin(Omega t) (negative: the response lags).
 */
#include "core/state_archive.h"

#include <Eigen/Core>

namespace pdamp::fem
{
  /** @brief Result of a first-harmonic fit. */
  struct HarmonicEstimate
  {
    double amplitude = 0.0; ///< A [signal units]
    double phase     = 0.0; ///< phi relative to sin(Omega t) [rad], in (-pi, pi]
    double mean      = 0.0; ///< c [signal units]
    unsigned long n_samples = 0; ///< samples fitted [-]
  };

  /** @brief Incremental least-squares fit at a fixed frequency. */
  class HarmonicFit
  {
  public:
    /** @param[in] frequency Omega / (2 pi) [Hz], positive */
    explicit HarmonicFit(double frequency);

    /** @brief Add one sample x(t). */
    void add(double t, double x);

    /** @brief Add the samples of another fit at the same frequency (the sums add). */
    void merge(const HarmonicFit& other);

    /** @brief Forget all samples. */
    void clear();

    /** @brief The fit so far (needs 3 samples spread over a cycle; std::runtime_error else). */
    HarmonicEstimate estimate() const;

    /** @brief Save or restore the sums and the recurrence (core/state_archive.h). */
    void checkpoint(StateArchive& a)
    {
      a(omega_, n_seen_, t_last_, c_last_, s_last_, h_, c_h_, s_h_, since_sync_, normal_, rhs_, n_);
    }

  private:
    /// cos and sin of omega t: by the angle-addition recurrence while the samples come at one
    /// spacing h, exact (std::cos, std::sin) at the first samples, at every sync_every-th and
    /// whenever the spacing changes. A coupled run adds one sample per step, and the two library
    /// calls were a tenth of the lumped model's coupled step. The recurrence's angle differs from
    /// omega t by omega times the times' own round-off (a run's times are compensated sums, equal
    /// to t_sync + k h within a few ulp of t) plus ~1e-16 per sample since the sync: the size of
    /// the round-off of omega t itself, ~1e-15 relative in the estimate.
    void basis(double t, double& c, double& s);

    static constexpr unsigned sync_every = 32;

    double   omega_;
    unsigned n_seen_ = 0;                            ///< samples seen (0, 1 or 2: more not counted)
    double   t_last_ = 0.0, c_last_ = 1.0, s_last_ = 0.0; ///< the last sample's t, cos and sin
    double   h_ = 0.0, c_h_ = 1.0, s_h_ = 0.0;           ///< spacing of the recurrence, cos and sin of omega h
    unsigned since_sync_ = 0;                             ///< samples by recurrence since the last exact one
    Eigen::Matrix3d normal_ = Eigen::Matrix3d::Zero(); ///< sum of g g^T, g = (1, cos, sin)
    Eigen::Vector3d rhs_    = Eigen::Vector3d::Zero(); ///< sum of g x
    unsigned long   n_      = 0;
  };
} // namespace pdamp::fem
