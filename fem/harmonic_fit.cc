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

  void HarmonicFit::basis(const double t, double& c, double& s)
  {
    const double h = t - t_last_;
    // The same spacing to 1e-6 relative: the times' round-off (a few ulp of t, 2e-13 s at
    // t = 1000 s) against a step of 1e-7 s or more.
    const bool same_spacing = n_seen_ >= 2 && std::abs(h - h_) <= 1e-6 * h_;
    if (same_spacing && since_sync_ < sync_every)
    {
      c = c_last_ * c_h_ - s_last_ * s_h_;
      s = s_last_ * c_h_ + c_last_ * s_h_;
      ++since_sync_;
    }
    else
    {
      c = std::cos(omega_ * t);
      s = std::sin(omega_ * t);
      // A new spacing is taken from this interval: near the start of a run (where the fits'
      // times begin) it is the step to the last bit.
      if (n_seen_ >= 1 && !same_spacing && h > 0.0)
      {
        h_   = h;
        c_h_ = std::cos(omega_ * h);
        s_h_ = std::sin(omega_ * h);
      }
      since_sync_ = 0;
    }
    n_seen_ = n_seen_ < 2 ? n_seen_ + 1 : 2;
    t_last_ = t;
    c_last_ = c;
    s_last_ = s;
  }

  void HarmonicFit::add(const double t, const double x)
  {
    double c, s;
    basis(t, c, s);
    const Eigen::Vector3d g(1.0, c, s);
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
