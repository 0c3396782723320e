#include "fem/harmonic_fit.h"

#include "core/constants.h"
#include "core/invalid_parameter.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <stdexcept>

namespace pdamp::fem
{
  HarmonicFit::HarmonicFit(const double frequency)
    : omega_(two_pi * frequency)
  {
    if (!(frequency > 0.0) || !std::isfinite(frequency))
      reject_parameter("drive/frequency", frequency, "must be positive for a harmonic fit");
  }

  void HarmonicFit::add(const double t, const double x)
  {
    const Eigen::Vector3d g(1.0, std::cos(omega_ * t), std::sin(omega_ * t));
    normal_.noalias() += g * g.transpose();
    rhs_.noalias() += g * x;
    ++n_;
  }

  void HarmonicFit::merge(const HarmonicFit& other)
  {
    if (other.omega_ != omega_)
      throw std::logic_error("harmonic fit: merging fits of different frequencies");
    normal_ += other.normal_;
    rhs_ += other.rhs_;
    n_ += other.n_;
  }

  void HarmonicFit::clear()
  {
    normal_.setZero();
    rhs_.setZero();
    n_ = 0;
  }

  HarmonicEstimate HarmonicFit::estimate() const
  {
    // Over whole cycles the normal matrix is nearly diag(n, n/2, n/2); LDLT with pivoting also
    // copes with the non-orthogonal short windows.
    const Eigen::LDLT<Eigen::Matrix3d> ldlt(normal_);
    if (n_ < 3 || ldlt.info() != Eigen::Success || !(ldlt.rcond() > 1e-12))
      throw std::runtime_error("harmonic fit: too few samples over the cycle");
    const Eigen::Vector3d c = ldlt.solve(rhs_);
    HarmonicEstimate      e;
    e.mean      = c[0];
    e.amplitude = std::hypot(c[1], c[2]);
    e.phase     = std::atan2(c[1], c[2]);
    e.n_samples = n_;
    return e;
  }
} // namespace pdamp::fem
