#include "dem/impact.h"

#include "dem/contact_law_registry.h"
#include "dem/contact_kinematics.h"
#include "core/invalid_parameter.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace pdamp::dem
{
  namespace
  {
    /// Peak of the parabola through (k-1, k, k+1) of samples y, k an interior discrete maximum.
    double parabolic_peak(const std::vector<double>& y, std::size_t k)
    {
      if (k == 0 || k + 1 >= y.size())
        return y[k];
      const double a = y[k - 1], b = y[k], c = y[k + 1];
      const double den = a - 2.0 * b + c;
      return den < 0.0 ? b - 0.125 * (c - a) * (c - a) / den : b;
    }
  } // namespace

  ImpactResult run_impact(const ImpactParameters& impact, const MaterialParameters& material,
                          double diameter, double dt)
  {
    impact.validate();
    material.validate();
    if (!(diameter > 0.0))
      pdamp::reject_parameter("particles/diameter", diameter, "must be positive");
    const double R     = 0.5 * diameter;
    const double theta = impact.angle_deg * pi / 180.0;
    const double v_n   = impact.speed * std::cos(theta), v_t = impact.speed * std::sin(theta);
    const bool   wall  = impact.target == ImpactTarget::wall;
    // Start 1.5 steps of approach apart (not a whole number of steps, so that the first
    // overlap is not a round-off residue); contact start is interpolated anyway.
    const double gap = 1.5 * v_n * dt;

    StepperSetup setup;
    setup.material              = material;
    setup.dt                    = dt;
    setup.inside_size           = Eigen::Vector3d::Constant(40.0 * R);
    setup.options.gravity_world = Eigen::Vector3d::Zero();
    const double h              = 20.0 * R;
    Particles    p;
    if (wall)
    {
      p.add(Eigen::Vector3d(0.0, 0.0, -h + R + gap), Eigen::Vector3d(v_t, 0.0, -v_n), R, material.density);
      p.omega_world[0] = Eigen::Vector3d(0.0, impact.spin, 0.0);
    }
    else
    {
      // Each sphere drifts +-v_t t_gap along z before touching: offset so the centres line up then.
      const double t_gap = gap / (2.0 * v_n), dz = v_t * t_gap;
      p.add(Eigen::Vector3d(-R - 0.5 * gap, 0.0, -dz), Eigen::Vector3d(v_n, 0.0, v_t), R, material.density);
      p.add(Eigen::Vector3d(R + 0.5 * gap, 0.0, dz), Eigen::Vector3d(-v_n, 0.0, -v_t), R, material.density);
      p.omega_world[0] = p.omega_world[1] = Eigen::Vector3d(0.0, impact.spin, 0.0);
    }
    // Relative normal velocity (approach > 0) and tangential contact-point velocity.
    auto rel = [&](const Particles& q, double& vn, double& vt) {
      if (wall)
      {
        vn = -q.velocity_world[0].z();
        vt = q.velocity_world[0].x() - R * q.omega_world[0].y();
      }
      else
      {
        vn = q.velocity_world[0].x() - q.velocity_world[1].x();
        vt = q.velocity_world[0].z() - q.velocity_world[1].z() -
             R * (q.omega_world[0].y() + q.omega_world[1].y());
      }
    };
    double vn0 = 0.0, vt0 = 0.0;
    rel(p, vn0, vt0);

    auto stepper = make_stepper(std::move(p), setup);
    const pdamp::CavityMotion rest;
    auto overlap = [&]() {
      const Particles& q = stepper->particles();
      if (wall)
        return R - stepper->cavity().distance(stepper->cavity().to_cavity(q.position_world[0]), 4);
      const std::uint32_t a = q.id[0] == 0 ? 0 : 1, b = 1 - a;
      return 2.0 * R - (q.position_world[a] - q.position_world[b]).norm();
    };
    auto normal_force = [&]() {
      const Particles& q = stepper->particles();
      if (wall)
        return q.force_world[0].z();
      const std::uint32_t a = q.id[0] == 0 ? 0 : 1;
      return -q.force_world[a].x();
    };

    const double t_c_est   = stepper->collision_time(wall ? v_n : 2.0 * v_n);
    const auto   max_steps = static_cast<std::uint64_t>(100.0 * (t_c_est + 2.0 * gap / v_n) / dt) + 1000;
    std::vector<double> alpha{overlap()}, force{normal_force()}, time{0.0};
    bool touched = false;
    std::uint64_t free_steps = 0;
    while (free_steps < 3)
    {
      if (stepper->n_steps() >= max_steps)
        throw std::runtime_error("impact: contact did not end within 100 collision times");
      stepper->step(rest);
      alpha.push_back(overlap());
      force.push_back(normal_force());
      time.push_back(stepper->time());
      if (alpha.back() > 0.0)
        touched = true;
      if (touched && alpha.back() <= 0.0 && stepper->n_touching_pairs() + stepper->n_touching_walls() == 0)
        ++free_steps;
    }

    ImpactResult res{};
    // Contact start and end: linear interpolation of the overlap's zero crossings.
    std::size_t first = 0, last = 0, k_max = 0, f_max = 0;
    for (std::size_t k = 1; k < alpha.size(); ++k)
      if (alpha[k] > 0.0)
      {
        if (first == 0)
          first = k;
        last = k;
        if (alpha[k] > alpha[k_max])
          k_max = k;
        if (force[k] > force[f_max])
          f_max = k;
      }
    const double t_in  = time[first - 1] + dt * (-alpha[first - 1]) / (alpha[first] - alpha[first - 1]);
    const double t_out = time[last] + dt * alpha[last] / (alpha[last] - alpha[last + 1]);
    res.contact_time_s = t_out - t_in;
    res.max_overlap_m  = parabolic_peak(alpha, k_max);
    res.max_force_n    = parabolic_peak(force, f_max);
    const Particles& q   = stepper->particles();
    double           vn1 = 0.0, vt1 = 0.0;
    rel(q, vn1, vt1);
    res.restitution            = -vn1 / vn0;
    res.tangential_restitution = vt0 != 0.0 ? -vt1 / vt0 : std::numeric_limits<double>::quiet_NaN();
    res.rebound_spin_rad_s     = q.omega_world[q.id[0] == 0 ? 0 : 1].y();
    res.collision_time_s       = t_c_est;
    res.steps                  = stepper->n_steps();
    return res;
  }
} // namespace pdamp::dem
