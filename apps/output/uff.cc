#include "apps/output/uff.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace pdamp::uff
{
  namespace
  {
    std::string i_field(const long value, const int width)
    {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%*ld", width, value);
      const std::string s(buffer);
      if (static_cast<int>(s.size()) > width)
        throw std::invalid_argument("UFF: integer " + s + " does not fit I" + std::to_string(width));
      return s;
    }

    /// An A field: printable ASCII only, left-justified, cut or padded to width; empty -> NONE.
    std::string a_field(const std::string& text, const std::size_t width)
    {
      std::string s;
      for (const char c : text.empty() ? std::string("NONE") : text)
        s.push_back(c >= 32 && c < 127 ? c : '?');
      s.resize(width, ' ');
      return s;
    }

    /// A whole ID line (80A1), without trailing blanks.
    std::string id_line(const std::string& text)
    {
      std::string s = a_field(text, 80);
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    }

    void begin(std::ostream& out, const int dataset) { out << i_field(-1, 6) << '\n' << i_field(dataset, 6) << '\n'; }

    void end(std::ostream& out) { out << i_field(-1, 6) << '\n'; }

    void axis_record(std::ostream& out, const Axis& a)
    {
      // Format(I10,3I5,2(1X,20A1))
      out << i_field(a.specific_data_type, 10) << i_field(a.length_exponent, 5) << i_field(a.force_exponent, 5)
          << i_field(a.temperature_exponent, 5) << ' ' << a_field(a.label, 20) << ' ' << a_field(a.units, 20) << '\n';
    }

    /// Values in lines of `per_line` fields each, every field `field(value_index)`.
    template <typename Field>
    void lines_of(std::ostream& out, const std::size_t n, const std::size_t per_line, Field field)
    {
      for (std::size_t k = 0; k < n; ++k)
      {
        out << field(k);
        if ((k + 1) % per_line == 0 || k + 1 == n)
          out << '\n';
      }
    }
  } // namespace

  std::string e_field(double x, const int width, const int digits)
  {
    if (!std::isfinite(x) || std::abs(x) >= 1e99)
      throw std::invalid_argument("UFF: value " + std::to_string(x) + " does not fit an E field");
    if (std::abs(x) < 1e-99)
      x = 0.0;
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%*.*E", width, digits, x);
    return buffer;
  }

  void write_units_si(std::ostream& out)
  {
    begin(out, 164);
    // Format(I10,20A1,I10): units code 1 (SI), description, temperature mode 2 (relative),
    // then Format(3D25.17) the factors length, force, temperature to SI and Format(D25.17)
    // the temperature offset.
    out << i_field(1, 10) << a_field("SI: Meter (newton)", 20) << i_field(2, 10) << '\n';
    auto d = [](const double v) {
      std::string s = e_field(v, 25, 17);
      s[s.find('E')] = 'D';
      return s;
    };
    out << d(1.0) << d(1.0) << d(1.0) << '\n' << d(273.15) << '\n';
    end(out);
  }

  void write_nodes(std::ostream& out, const std::vector<Node>& nodes)
  {
    begin(out, 2411);
    for (const Node& n : nodes)
    {
      // Record 1, Format(4I10): label, export coordinate system, displacement coordinate
      // system, colour; record 2, Format(1P3D25.16): coordinates.
      out << i_field(n.label, 10) << i_field(0, 10) << i_field(0, 10) << i_field(11, 10) << '\n'
          << e_field(n.x[0], 25, 16) << e_field(n.x[1], 25, 16) << e_field(n.x[2], 25, 16) << '\n';
    }
    end(out);
  }

  void write_normal_mode(std::ostream& out, const NormalMode& m)
  {
    const std::size_t ndv = m.values_per_node;
    if ((ndv != 3 && ndv != 6) || m.values.size() != ndv * m.nodes.size())
      throw std::invalid_argument("UFF 55: 3 or 6 values per node, for every node");
    begin(out, 55);
    for (const auto& line : m.id)
      out << id_line(line) << '\n';
    // Record 6, Format(6I10): model type 1 structural, analysis type 2 normal mode, data
    // characteristic 2 (3 DOF translation) or 3 (6 DOF translation and rotation), specific
    // data type 8 displacement, data type 2 real, values per node.
    out << i_field(1, 10) << i_field(2, 10) << i_field(ndv == 3 ? 2 : 3, 10) << i_field(8, 10) << i_field(2, 10)
        << i_field(static_cast<long>(ndv), 10) << '\n';
    // Record 7, Format(8I10): 2 integer and 4 real parameters; load case, mode number.
    out << i_field(2, 10) << i_field(4, 10) << i_field(m.load_case, 10) << i_field(m.mode_number, 10) << '\n';
    // Record 8, Format(6E13.5): frequency [Hz], modal mass, viscous and hysteretic damping ratio.
    out << e_field(m.frequency_hz, 13, 5) << e_field(m.modal_mass, 13, 5) << e_field(m.viscous_damping_ratio, 13, 5)
        << e_field(m.hysteretic_damping_ratio, 13, 5) << '\n';
    // Records 9 (Format(I10), node) and 10 (Format(6E13.5), its values), node by node.
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
    {
      out << i_field(m.nodes[i], 10) << '\n';
      lines_of(out, ndv, 6, [&](const std::size_t c) { return e_field(m.values[ndv * i + c], 13, 5); });
    }
    end(out);
  }

  Axis time_axis() { return {17, 0, 0, 0, "Time", "s"}; }
  Axis frequency_axis() { return {18, 0, 0, 0, "Frequency", "Hz"}; }
  Axis displacement_axis() { return {8, 1, 0, 0, "Displacement", "m"}; }
  Axis acceleration_axis() { return {12, 1, 0, 0, "Acceleration", "m/s^2"}; }
  Axis force_axis() { return {13, 0, 1, 0, "Force", "N"}; }
  Axis no_axis() { return {0, 0, 0, 0, "NONE", "NONE"}; }

  void write_function(std::ostream& out, const Function& f)
  {
    const bool        complex = !f.imag.empty();
    const bool        even    = f.x.empty();
    const std::size_t n       = f.real.size();
    if ((complex && f.imag.size() != n) || (!even && f.x.size() != n) || n == 0)
      throw std::invalid_argument("UFF 58: abscissa, real and imaginary parts must have the same, nonzero length");
    begin(out, 58);
    for (const auto& line : f.id)
      out << id_line(line) << '\n';
    // Record 6, Format(2(I5,I10),2(1X,10A1,I10,I4)).
    out << i_field(f.function_type, 5) << i_field(f.function_id, 10) << i_field(f.version, 5)
        << i_field(f.load_case, 10) << ' ' << a_field(f.response_entity, 10) << i_field(f.response_node, 10)
        << i_field(f.response_direction, 4) << ' ' << a_field(f.reference_entity, 10)
        << i_field(f.reference_node, 10) << i_field(f.reference_direction, 4) << '\n';
    // Record 7, Format(3I10,3E13.5): ordinate type (4 real, 6 complex; double precision), number
    // of values (pairs when uneven), spacing (1 even, 0 uneven), abscissa minimum and
    // increment (0 when uneven), z-axis value.
    out << i_field(complex ? 6 : 4, 10) << i_field(static_cast<long>(n), 10) << i_field(even ? 1 : 0, 10)
        << e_field(even ? f.abscissa_min : 0.0, 13, 5) << e_field(even ? f.abscissa_increment : 0.0, 13, 5)
        << e_field(f.z_value, 13, 5) << '\n';
    // Records 8-11: abscissa, ordinate (numerator), ordinate denominator, z axis.
    axis_record(out, f.abscissa);
    axis_record(out, f.ordinate);
    axis_record(out, f.denominator);
    axis_record(out, f.z_axis);
    // Record 12, double precision: case 5 real even 4E20.12; case 6 real uneven
    // 2(E13.5,E20.12); case 7 complex even 4E20.12; case 8 complex uneven E13.5,2E20.12.
    if (even && !complex)
      lines_of(out, n, 4, [&](const std::size_t k) { return e_field(f.real[k], 20, 12); });
    else if (even)
      lines_of(out, 2 * n, 4, [&](const std::size_t j) {
        return e_field(j % 2 == 0 ? f.real[j / 2] : f.imag[j / 2], 20, 12);
      });
    else if (!complex)
      lines_of(out, n, 2, [&](const std::size_t k) { return e_field(f.x[k], 13, 5) + e_field(f.real[k], 20, 12); });
    else
      lines_of(out, n, 1, [&](const std::size_t k) {
        return e_field(f.x[k], 13, 5) + e_field(f.real[k], 20, 12) + e_field(f.imag[k], 20, 12);
      });
    end(out);
  }
} // namespace pdamp::uff
