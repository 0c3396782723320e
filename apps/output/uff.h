#pragma once
/**
 * @file uff.h
 * @brief Writer of the Universal File Format (UFF, the ASCII "universal file" of SDRC I-DEAS,
 * read by most modal-analysis tools), for the datasets pdamp exports:
 *
 * - 164 units: SI (units code 1, "SI: Meter (newton)"), written first in every file;
 * - 2411 nodes, double precision;
 * - 55 data at nodes, normal modes (analysis type 2), real, 3 or 6 values per node;
 * - 58 function at a nodal degree of freedom, ASCII, double precision: real or complex
 *   ordinate, even or uneven abscissa (the spec's data cases 5 to 8).
 *
 * Every dataset is delimited by a line `    -1` (I6) before and after, the second line holds
 * the dataset number (I6). Records follow the published field formats (I-DEAS universal file
 * dataset descriptions, as also implemented by e.g. pyuff): ID lines 80A1, integers I10/I5/I4,
 * reals E13.5 in headers and in dataset 55, D25.17 in dataset 164, D25.16 in dataset 2411 and
 * E20.12 for double-precision data in dataset 58. Notes on the choices within the spec:
 * - exponents are written with `E` (dataset 164: `D`, as I-DEAS writes it): a Fortran D edit
 *   descriptor reads either, and readers that parse with a C/Python float (pyuff's 2411
 *   reader) accept only `E`;
 * - E fields have two exponent digits, so a value below 1e-99 in magnitude is written as 0 and
 *   one above 1e99 is refused (std::invalid_argument);
 * - text fields are ASCII, left-justified, cut to their width; an empty label is `NONE`.
 * Nothing here knows pdamp's models: apps/output/uff_export.h fills these structs.
 */
#include <array>
#include <ostream>
#include <string>
#include <vector>

namespace pdamp::uff
{
  /** @brief Dataset 164 for SI units (length m, force N, temperature K): factors 1, offset 273.15. */
  void write_units_si(std::ostream& out);

  /** @brief One node of dataset 2411. */
  struct Node
  {
    int                   label = 0;
    std::array<double, 3> x     = {0.0, 0.0, 0.0}; ///< coordinates in the global system [m]
  };

  /** @brief Dataset 2411: nodes in the global Cartesian system 0, displacements in it too. */
  void write_nodes(std::ostream& out, const std::vector<Node>& nodes);

  /** @brief One normal mode for dataset 55 (analysis type 2, structural, displacement). */
  struct NormalMode
  {
    std::array<std::string, 5> id;                  ///< ID lines 1-5
    int                        load_case   = 1;
    int                        mode_number = 1;
    double                     frequency_hz          = 0.0;
    double                     modal_mass            = 0.0; ///< for the shape as written [kg]
    double                     viscous_damping_ratio = 0.0; ///< [-]
    double                     hysteretic_damping_ratio = 0.0; ///< [-]
    /** @brief 3 (translations x, y, z) or 6 (and rotations about x, y, z) values per node. */
    unsigned int               values_per_node = 6;
    std::vector<int>           nodes;  ///< node labels
    std::vector<double>        values; ///< nodes.size() x values_per_node, node by node
  };

  /** @brief Dataset 55 of one mode (data characteristic 2 or 3, specific data type 8, real). */
  void write_normal_mode(std::ostream& out, const NormalMode& mode);

  /** @brief Data characteristics of one axis of dataset 58 (records 8 to 11). */
  struct Axis
  {
    int         specific_data_type = 0; ///< 0 unknown, 8 displacement, 12 acceleration, 13 excitation force, 17 time, 18 frequency, ...
    int         length_exponent      = 0;
    int         force_exponent       = 0;
    int         temperature_exponent = 0;
    std::string label;                  ///< axis label (20 characters)
    std::string units;                  ///< units label (20 characters)
  };

  /** @name Axes pdamp uses (SI, unit exponents as the spec defines them). */
  ///@{
  Axis time_axis();         ///< 17, "Time", "s"
  Axis frequency_axis();    ///< 18, "Frequency", "Hz"
  Axis displacement_axis(); ///< 8, length exponent 1, "Displacement", "m"
  Axis acceleration_axis(); ///< 12, length exponent 1, "Acceleration", "m/s^2"
  Axis force_axis();        ///< 13, force exponent 1, "Force", "N"
  Axis no_axis();           ///< 0, "NONE", "NONE"
  ///@}

  /** @brief One function of dataset 58, ASCII, double precision. */
  struct Function
  {
    std::array<std::string, 5> id;             ///< ID lines 1-5 (line 3: date and time)
    int         function_type   = 0;           ///< 1 time response, 4 frequency response function, ...
    int         function_id     = 0;
    int         version         = 0;
    int         load_case       = 0;           ///< 0: single-point excitation
    std::string response_entity = "NONE";
    int         response_node   = 0;
    int         response_direction = 0;        ///< 0 scalar, 1..3 +X..+Z, 4..6 +RX..+RZ, negative for -
    std::string reference_entity = "NONE";
    int         reference_node   = 0;
    int         reference_direction = 0;
    Axis        abscissa, ordinate, denominator, z_axis;
    double      z_value = 0.0;
    /** @brief Even abscissa when x is empty: x_k = abscissa_min + k abscissa_increment. */
    std::vector<double> x;
    double              abscissa_min       = 0.0;
    double              abscissa_increment = 0.0;
    std::vector<double> real;                  ///< ordinate (real part)
    std::vector<double> imag;                  ///< imaginary part; empty for real data
  };

  /** @brief Dataset 58 (ordinate type 4 real or 6 complex, double precision). */
  void write_function(std::ostream& out, const Function& f);

  /** @brief Fortran-style `Ew.d` of x (uppercase exponent, two exponent digits), width w. */
  std::string e_field(double x, int width, int digits);
} // namespace pdamp::uff
