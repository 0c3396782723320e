#include "fem/solid/mode_classification.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <numeric>
#include <stdexcept>

namespace pdamp::fem
{
  std::string to_string(const ModeClass c)
  {
    switch (c)
    {
      case ModeClass::vertical_bending: return "vertical bending";
      case ModeClass::lateral_bending: return "lateral bending";
      case ModeClass::torsion: return "torsion";
      case ModeClass::axial: return "axial";
      case ModeClass::other: break;
    }
    return "other";
  }

  namespace
  {
    // Section-motion parameters p = (a0, a1, a2, b0, c0, t): the model value of a dof of
    // component c at centred (y, z) is row(c, y, z) . p.
    Eigen::Matrix<double, 6, 1> basis(const unsigned int c, const double y, const double z)
    {
      Eigen::Matrix<double, 6, 1> r = Eigen::Matrix<double, 6, 1>::Zero();
      if (c == 0)
        r << 1.0, y, z, 0.0, 0.0, 0.0;
      else if (c == 1)
        r << 0.0, 0.0, 0.0, 1.0, 0.0, -z;
      else
        r << 0.0, 0.0, 0.0, 0.0, 1.0, y;
      return r;
    }

    // Add one section's energy parts to the sums (order of ModeShares).
    void add_section(const std::vector<Eigen::Index>&  dofs,
                     const Eigen::Matrix3Xd&           points,
                     const std::vector<unsigned int>&  components,
                     const Eigen::VectorXd&            weights,
                     const Eigen::VectorXd&            field,
                     std::array<double, 5>&            parts)
    {
      double w_sum = 0.0, y_c = 0.0, z_c = 0.0;
      for (const Eigen::Index d : dofs)
      {
        w_sum += weights[d];
        y_c += weights[d] * points(1, d);
        z_c += weights[d] * points(2, d);
      }
      if (!(w_sum > 0.0))
        return;
      y_c /= w_sum;
      z_c /= w_sum;
      // Weighted least squares for p; the minimum-norm solution covers sections whose nodes
      // do not determine every parameter.
      Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> rhs    = Eigen::Matrix<double, 6, 1>::Zero();
      for (const Eigen::Index d : dofs)
      {
        const auto b = basis(components[static_cast<std::size_t>(d)], points(1, d) - y_c,
                             points(2, d) - z_c);
        normal += weights[d] * b * b.transpose();
        rhs += weights[d] * field[d] * b;
      }
      const Eigen::Matrix<double, 6, 1> p = normal.completeOrthogonalDecomposition().solve(rhs);
      for (const Eigen::Index d : dofs)
      {
        const unsigned int c = components[static_cast<std::size_t>(d)];
        const double       y = points(1, d) - y_c, z = points(2, d) - z_c, w = weights[d];
        const auto         b = basis(c, y, z);
        const double       residual = field[d] - b.dot(p);
        parts[4] += w * residual * residual;
        if (c == 0)
        {
          parts[3] += w * p[0] * p[0];
          parts[1] += w * (p[1] * y) * (p[1] * y);
          parts[0] += w * (p[2] * z) * (p[2] * z);
        }
        else if (c == 1)
        {
          parts[1] += w * p[3] * p[3];
          parts[2] += w * (p[5] * z) * (p[5] * z);
        }
        else
        {
          parts[0] += w * p[4] * p[4];
          parts[2] += w * (p[5] * y) * (p[5] * y);
        }
      }
    }
  } // namespace

  ModeShares section_shares(const Eigen::Matrix3Xd&          points,
                            const std::vector<unsigned int>& components,
                            const Eigen::VectorXd&           weights,
                            const Eigen::VectorXd&           field,
                            const double                     plane_tolerance)
  {
    const Eigen::Index n = points.cols();
    if (field.size() != n || weights.size() != n || components.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument("mode classification: one point, component, weight per value");
    std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
    std::iota(order.begin(), order.end(), Eigen::Index(0));
    std::sort(order.begin(), order.end(),
              [&](Eigen::Index a, Eigen::Index b) { return points(0, a) < points(0, b); });
    std::array<double, 5>     parts{};
    std::vector<Eigen::Index> section;
    double                    x_start = 0.0;
    for (const Eigen::Index d : order)
    {
      if (!section.empty() && points(0, d) - x_start > plane_tolerance)
      {
        add_section(section, points, components, weights, field, parts);
        section.clear();
      }
      if (section.empty())
        x_start = points(0, d);
      section.push_back(d);
    }
    if (!section.empty())
      add_section(section, points, components, weights, field, parts);
    const double total = parts[0] + parts[1] + parts[2] + parts[3] + parts[4];
    if (!(total > 0.0))
      return ModeShares{0.0, 0.0, 0.0, 0.0, 1.0};
    return ModeShares{parts[0] / total, parts[1] / total, parts[2] / total, parts[3] / total,
                      parts[4] / total};
  }

  std::vector<ModeClassification> classify_modes(const Eigen::Matrix3Xd&          points,
                                                 const std::vector<unsigned int>& components,
                                                 const Eigen::VectorXd&           weights,
                                                 const Eigen::MatrixXd&           fields,
                                                 const double                     plane_tolerance)
  {
    std::vector<ModeClassification> out;
    std::array<unsigned int, 5>     count{};
    for (Eigen::Index i = 0; i < fields.cols(); ++i)
    {
      ModeClassification m;
      m.shares = section_shares(points, components, weights, fields.col(i), plane_tolerance);
      const std::array<double, 5> s{m.shares.vertical, m.shares.lateral, m.shares.torsion,
                                    m.shares.axial, m.shares.other};
      const auto k = static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin());
      m.kind  = static_cast<ModeClass>(k);
      m.order = ++count[k];
      out.push_back(m);
    }
    return out;
  }
} // namespace pdamp::fem
