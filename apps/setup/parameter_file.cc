// deal.II ParameterHandler glue for the case file. The only translation unit of the program that
// includes parameter_handler.h (deal.II headers cost ~13 s a file to compile).
#include "apps/setup/parameter_file.h"

#include "core/invalid_parameter.h"
#include "core/named_options.h"
#include "dem/contact_law_registry.h"

#include <deal.II/base/parameter_handler.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <type_traits>

namespace dealii::Patterns::Tools
{
  /// Keyword options (core/named_options.h) bound with add_parameter(): the Selection pattern
  /// and both conversions come from the enum's keyword table, the one place it is spelled.
  template <class T>
  struct Convert<T, typename std::enable_if<std::is_enum<T>::value>::type>
  {
    static std::unique_ptr<PatternBase> to_pattern()
    {
      return std::make_unique<Selection>(pdamp::option_keywords<T>("|"));
    }
    static std::string to_string(const T& value, const PatternBase& = *to_pattern())
    {
      return pdamp::option_keyword(value);
    }
    // The pattern has accepted the text before this is called, so the parse cannot fail.
    static T to_value(const std::string& text, const PatternBase& = *to_pattern())
    {
      return pdamp::parse_option<T>("keyword option", text);
    }
  };
} // namespace dealii::Patterns::Tools

namespace pdamp
{
  namespace
  {
    using dealii::ParameterHandler;
    namespace Patterns = dealii::Patterns;

    /// Bounds are physical sanity limits, wide enough for any damper study and tight enough to
    /// catch a unit slip (a length typed in mm, a modulus in GPa).
    Patterns::Double length(const double max_m) { return Patterns::Double(0.0, max_m); }
    Patterns::Double nonnegative() { return Patterns::Double(0.0); }

    void declare_beam(ParameterHandler& prm, fem::BeamParameters& p)
    {
      prm.enter_subsection("beam");
      prm.add_parameter("length", p.length, "Cantilever length L [m]", length(10.0));
      prm.add_parameter("width", p.width, "Cross-section width b [m]", length(1.0));
      prm.add_parameter("thickness", p.thickness, "Cross-section thickness h, in the vibration direction [m]",
                        length(1.0));
      prm.add_parameter("youngs_modulus", p.youngs_modulus, "Young's modulus E [Pa]", Patterns::Double(0.0, 1e13));
      prm.add_parameter("poisson", p.poisson, "Poisson's ratio nu [-] (solid model)", Patterns::Double(-1.0, 0.5));
      prm.add_parameter("density", p.density, "Density rho [kg/m^3]", Patterns::Double(0.0, 1e5));
      prm.add_parameter("damping_ratio", p.damping_ratio,
                        "Modal damping ratio of the first mode [-] (0.002 = loss factor 0.004)",
                        Patterns::Double(0.0, 1.0));
      prm.add_parameter("elements", p.elements, "Euler-Bernoulli elements along the beam [-]",
                        Patterns::Integer(1, 10000));
      prm.add_parameter("mass_matrix", p.mass_matrix,
                        "Euler-Bernoulli mass matrix: consistent, or lumped (HRZ diagonal; larger stable step)");
      prm.leave_subsection();
    }

    void declare_cavity(ParameterHandler& prm, fem::CavityParameters& p)
    {
      prm.enter_subsection("cavity");
      prm.add_parameter("length", p.length, "Inside length along the beam, x [m]", length(1.0));
      prm.add_parameter("width", p.width, "Inside width across the beam, y [m]", length(1.0));
      prm.add_parameter("height", p.height, "Inside height, z = vibration direction [m]", length(1.0));
      prm.add_parameter("mass", p.mass, "Mass of the empty cavity [kg]", Patterns::Double(0.0, 100.0));
      prm.add_parameter("offset", p.offset, "Height of the inside centre above the beam's top face [m]",
                        length(1.0));
      prm.add_parameter("setback", p.setback,
                        "Distance of the inside centre from the beam's free end, along x [m]", length(10.0));
      prm.add_parameter("rotation", p.rotation,
                        "follow: the cavity turns with the structure (the continuum models' slope at the "
                        "cavity); none: it follows the translation only and the fill's moment is not applied, "
                        "to measure what the rotation does (the lumped model never turns)");
      prm.leave_subsection();
    }

    void declare_particles(ParameterHandler& prm, dem::ParticlesParameters& p)
    {
      prm.enter_subsection("particles");
      prm.add_parameter("count", p.count, "Number of spheres [-] (0: empty cavity)", Patterns::Integer(0, 10000000));
      prm.add_parameter("diameter", p.diameter, "Sphere diameter [m]", length(1.0));
      prm.add_parameter("seed", p.seed, "Seed of the random initial placement [-]", Patterns::Integer(0));
      prm.add_parameter("start_file", p.start_file,
                        "LAMMPS data file with start positions (empty: random placement from the seed); a "
                        "relative path in a case file is relative to the case file's directory, one given "
                        "with --set to the current directory",
                        Patterns::Anything());
      prm.add_parameter("model", p.model,
                        "dem: the spheres are simulated; rigid: the fill's mass rides as a rigid body at the "
                        "cavity centre, carried as a fill at rest loads the structure (the paper's added-mass "
                        "case); auto: rigid at a point whose start keeps the cavity's acceleration, predicted "
                        "with the fill rigid, below particles/rigid_below g, dem elsewhere (docs/rigid-fill)");
      prm.add_parameter("rigid_below", p.rigid_below,
                        "Cavity acceleration / g below which particles/model = auto takes the rigid fill [-]: "
                        "the predicted steady level from the steady start or after a rigid point, about twice "
                        "it from rest, after a simulated fill that rode along the level plus the free "
                        "response of the step from its frequency (docs/rigid-fill)",
                        Patterns::Double(0.0, 1.0));
      prm.add_parameter("skin", p.skin,
                        "Neighbour skin as a fraction of the largest diameter [-]: changes the speed, not the "
                        "contacts (rebuilt when a sphere has moved half of it)",
                        Patterns::Double(0.0, 10.0));
      prm.leave_subsection();
    }

    void declare_material(ParameterHandler& prm, dem::MaterialParameters& p)
    {
      prm.enter_subsection("material");
      prm.add_parameter("density", p.density, "Sphere density [kg/m^3]", Patterns::Double(0.0, 1e5));
      prm.add_parameter("poisson", p.poisson, "Sphere Poisson's ratio [-]", Patterns::Double(-1.0, 0.5));
      prm.add_parameter("E0", p.E0, "Long-time modulus of Psi(t) = E0 + E1 exp(-t/tau1) [Pa] (paper eq. 6)",
                        Patterns::Double(0.0, 1e13));
      prm.add_parameter("E1", p.E1, "Relaxing modulus of Psi(t) [Pa] (paper eq. 6; 0: elastic Hertz)",
                        Patterns::Double(0.0, 1e13));
      prm.add_parameter("tau1", p.tau1, "Relaxation time of Psi(t) [s] (paper eq. 6)", Patterns::Double(0.0, 1.0));
      prm.add_parameter("friction", p.friction,
                        "Coulomb friction coefficient, particle-particle and particle-wall [-] (paper eq. 13)",
                        Patterns::Double(0.0, 10.0));
      // The names, the pattern and the help come from the registry, the one list of laws.
      prm.add_parameter("contact_law", p.contact_law, dem::contact_law_help(),
                        Patterns::Selection(dem::contact_law_keywords("|")));
      prm.add_parameter("youngs_modulus", p.youngs_modulus, "Young's modulus of hertz-mindlin [Pa]",
                        Patterns::Double(0.0, 1e13));
      prm.add_parameter("restitution", p.restitution, "Restitution coefficient of hertz-mindlin [-]",
                        Patterns::Double(0.0, 1.0));
      prm.add_parameter("damping", p.damping,
                        "How hertz-mindlin's damping follows from restitution: tsuji (Tsuji et al.'s fit, as LAMMPS' "
                        "damping tsuji and the peers' decks; 0.8 rebounds at 0.853) or restitution (solved so that "
                        "an impact rebounds at restitution, at every speed and size)");
      prm.add_parameter("wall_stiffness", p.wall_stiffness,
                        "Particle-wall contact stiffness: rigid (E* = E/(1-nu^2), R* = R; docs/design.md section 2) "
                        "or pair (the particle-particle E* and G*, as the peers' decks give their walls)");
      prm.add_parameter("olson_increment", p.olson_increment,
                        "olson load increment alpha^(1/2) alpha-dot dt: midpoint (paper eqs. 11-12 as printed) or "
                        "exact (integral over the step; exact Hertz when E1 = 0, second order at contact onset)");
      prm.leave_subsection();
    }

    void declare_structure(ParameterHandler& prm, fem::StructureParameters& s, fem::SolidParameters& solid)
    {
      prm.enter_subsection("structure");
      std::string models;
      for (const fem::StructureModelTraits& t : fem::structure_models)
        models += (models.empty() ? "" : "; ") + std::string(t.keyword) + ": " + t.description;
      prm.add_parameter("model", s.model, "Structure carrying the cavity: " + models);
      // `auto` or a count: declared as text, turned into s.modes / modes_auto by its action.
      prm.declare_entry("modes", Patterns::Tools::to_string(s.modes), Patterns::Anything(),
                        "Modes K kept by the modal models [-], or auto: at each drive frequency the fewest whose "
                        "truncation error (tip receptance, and the cavity's receptance to the fill's force and "
                        "moment) is within structure/modes_tolerance of all the EB beam's (eb-modal) or of the "
                        "solid's first 40 (solid-modal; 16 with mode_selection = vertical-bending)");
      prm.add_action("modes", [&s](const std::string& text) {
        if (text == "auto")
        {
          s.modes_auto = true;
          return;
        }
        char*      end   = nullptr;
        const long value = std::strtol(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || value < 1 || value > 1000)
          throw UsageError("structure/modes = " + text + ": must be auto or a whole number from 1 to 1000");
        s.modes_auto = false;
        s.modes      = static_cast<unsigned int>(value);
      });
      prm.add_parameter("modes_tolerance", s.modes_tolerance,
                        "structure/modes = auto: largest truncation error at a drive frequency, relative to the "
                        "point's damped tip amplitude [-]",
                        Patterns::Double(1e-12, 0.5));
      prm.add_parameter("mode_selection", s.mode_selection,
                        "Which K modes solid-modal keeps: first (the lowest K of any class: vertical, lateral, "
                        "torsion, ...) or vertical-bending (the lowest K vertical-bending modes); the beam models "
                        "have vertical bending only");
      prm.leave_subsection();

      prm.enter_subsection("solid");
      prm.add_parameter("refinement", solid.refinement, "Global refinements of the generated bar mesh [-]",
                        Patterns::Integer(0, 8));
      prm.add_parameter("degree", solid.degree, "Polynomial degree of the solid elements [-]",
                        Patterns::Integer(1, 4));
      prm.add_parameter("mesh_file", solid.mesh_file,
                        "Gmsh mesh file to read instead of generating one (empty: generate); a relative path in "
                        "a case file is relative to the case file's directory, one given with --set to the "
                        "current directory",
                        Patterns::Anything());
      prm.leave_subsection();
    }

    void declare_run(ParameterHandler& prm, coupling::CaseParameters& c)
    {
      prm.enter_subsection("drive");
      prm.add_parameter("frequency", c.drive.frequency, "Drive frequency [Hz]", Patterns::Double(0.0, 1e6));
      prm.add_parameter("level", c.drive.level,
                        "200mV / 400mV: force calibrated to 0.2 / 0.4 mm undamped resonant tip amplitude of the "
                        "empty-cavity beam (docs/design.md section 1); force: drive/force",
                        Patterns::Selection("200mV|400mV|force"));
      prm.add_parameter("force", c.drive.force, "Force amplitude when drive/level = force [N]",
                        Patterns::Double(0.0, 1e6));
      prm.add_parameter("location", c.drive.location, "Stinger position from the root, continuum models [m]",
                        length(10.0));
      prm.leave_subsection();

      prm.enter_subsection("time");
      // `auto` or seconds: declared as text, turned into c.time.dt / dt_auto by its action.
      prm.declare_entry("dt", Patterns::Tools::to_string(c.time.dt),
                        Patterns::Anything(),
                        "Time step [s] (paper: 0.5e-6), or auto: the largest step whose predicted error of the "
                        "run's answer is within time/accuracy and that resolves the scene's fastest contact in at least "
                        "3.75 steps (coupling/answer_error.h, docs/speed-accuracy/README.md)");
      prm.add_action("dt", [&c](const std::string& text) {
        if (text == "auto")
        {
          c.time.dt_auto = true;
          return;
        }
        char*        end   = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !(value > 0.0 && value <= 1.0))
          throw UsageError("time/dt = " + text + ": must be auto or a step in seconds in (0, 1]");
        c.time.dt_auto = false;
        c.time.dt      = value;
      });
      prm.add_parameter("accuracy", c.time.accuracy,
                        "Relative error from the step of the run's answer (a point's tip amplitude, a shaken "
                        "cavity's dissipated power, an impact's energy lost) that time/dt = auto asks for, and "
                        "above which a fixed time/dt is warned of [-]",
                        Patterns::Double(1e-6, 0.5));
      prm.add_parameter("settle", c.time.settle, "Least settling of the fill, structure at rest [s]", nonnegative());
      prm.add_parameter("settle_max", c.time.settle_max,
                        "Most settling time [s]; a fill not at rest by then is reported with a warning", nonnegative());
      prm.add_parameter("settle_kinetic", c.time.settle_kinetic,
                        "The fill is at rest when its kinetic energy is below this fraction of m g d (fill mass, "
                        "gravity, largest diameter) [-]",
                        Patterns::Double(1e-300, 1.0));
      prm.add_parameter("start", c.time.start,
                        "How a fresh point starts: steady (static equilibrium under the fill's weight plus the "
                        "linear steady state with the fill as rigid added mass), rest (static equilibrium at rest) "
                        "or thrown (steady, the fill thrown up to half its free height); sweep/mode = fresh runs "
                        "sweep/starts instead");
      prm.add_parameter("min", c.time.min, "Least simulated drive time of a frequency point [s]", nonnegative());
      prm.add_parameter("max", c.time.max, "Most simulated drive time of a frequency point [s] (paper: 15)",
                        nonnegative());
      prm.add_parameter("substeps", c.time.substeps,
                        "DEM steps per structure step (multi-rate, mean wall force) [-]; 0: automatic: 1 "
                        "with particles (exact energy exchange), else the most with omega_max Dt <= 0.3 "
                        "and omega_drive Dt <= 0.005",
                        Patterns::Integer(0, 100000));
      prm.leave_subsection();

      prm.enter_subsection("steady");
      prm.add_parameter("batch_cycles", c.steady.batch_cycles,
                        "Whole drive cycles per batch of the batch-means estimate, doubled while the batches are "
                        "correlated [-]",
                        Patterns::Integer(1, 100000));
      prm.add_parameter("tolerance", c.steady.tolerance,
                        "Steady when the amplitude's standard error is below this, relative, with no trend left "
                        "(after time/min) [-]",
                        Patterns::Double(0.0, 1.0));
      prm.leave_subsection();

      prm.enter_subsection("sweep");
      prm.add_parameter("frequencies", c.sweep.frequencies, "Frequencies [Hz]: comma-separated frequencies or `start:stop:step` ranges",
                        Patterns::Anything());
      prm.add_parameter("mode", c.sweep.mode,
                        "fresh: new start per point (paper); up/down/both: continue from the previous point");
      prm.add_parameter("starts", c.sweep.starts,
                        "Fresh points: the starts each frequency runs from, comma-separated (steady, rest, thrown); "
                        "where the first two end on different outcomes a thrown start is added. A structure "
                        "without a simulated fill has one steady state and runs the first only",
                        Patterns::Anything());
      prm.add_parameter("refine_rounds", c.sweep.refine_rounds,
                        "Most rounds that add points where a curve bends (its peak to a tenth of its half-power "
                        "width, jumps) and other starts where outcomes differ; 0: the grid only [-]",
                        Patterns::Integer(0, 20));
      prm.add_parameter("check_time", c.sweep.check_time,
                        "--check-step: every run of the check runs this long (time/min = time/max, so a pair "
                        "shares its window; longer where the lowest checked frequency needs it for 10 "
                        "batches): cheaper, since the paired difference settles sooner than a point, but a "
                        "run caught in an excursion is not run on; 0: the points' own stopping rule [s] "
                        "(docs/step-check)",
                        Patterns::Double(0.0, 1e4));
      prm.leave_subsection();

      prm.enter_subsection("characterize");
      prm.add_parameter("gamma", c.characterize.gamma,
                        "The cells' cavity acceleration amplitudes A w^2 / g [-]: comma-separated values or "
                        "`start:stop:step` ranges",
                        Patterns::Anything());
      prm.add_parameter("frequencies", c.characterize.frequencies,
                        "The cells' drive frequencies [Hz]: comma-separated values or `start:stop:step` ranges",
                        Patterns::Anything());
      prm.add_parameter("ring_in", c.characterize.ring_in,
                        "Whole cycles shaken and discarded after the fill settles, before the measured ones [-]",
                        Patterns::Integer(1, 100000));
      prm.add_parameter("ring_in_time", c.characterize.ring_in_time,
                        "And the ring-in at least this long: more whole cycles at a higher frequency [s]",
                        nonnegative());
      prm.add_parameter("cycles", c.characterize.cycles,
                        "Most whole cycles measured per cell, in 8 batches for the standard errors [-]",
                        Patterns::Integer(8, 1000000));
      prm.add_parameter("target_error", c.characterize.target_error,
                        "A cell stops measuring at the first 8, 16, ... cycles where the standard error of "
                        "M*/m is at most this fraction of |M*/m| (0: always characterize/cycles) [-]",
                        nonnegative());
      prm.add_parameter("seeds", c.characterize.seeds,
                        "Fills per cell (particles/seed, +1, ...): the cell is their ensemble [-]",
                        Patterns::Integer(1, 1000));
      prm.add_parameter("thrown", c.characterize.thrown,
                        "Each cell also from a thrown start (the fill thrown up to half its free height after "
                        "settling), reported beside the settled start");
      prm.leave_subsection();
    }

    void declare_scenes(ParameterHandler& prm, dem::ImpactParameters& impact, dem::ShakeParameters& shake)
    {
      prm.enter_subsection("impact");
      prm.add_parameter("target", impact.target, "wall: sphere on a rigid wall; sphere: two identical spheres");
      prm.add_parameter("speed", impact.speed, "Approach speed of each sphere [m/s]", Patterns::Double(0.0, 1e3));
      prm.add_parameter("angle_deg", impact.angle_deg, "Angle of incidence from the normal [deg]",
                        Patterns::Double(0.0, 90.0));
      prm.add_parameter("spin", impact.spin, "Initial spin, about the normal of the plane of incidence [rad/s]",
                        Patterns::Double());
      prm.leave_subsection();

      prm.enter_subsection("shake");
      prm.add_parameter("form", shake.form, "sin: z = A sin(wt); one-minus-cos: z = A (1 - cos wt) (peers' decks)");
      prm.add_parameter("amplitude", shake.amplitude, "Amplitude A [m] (default: 5 g at 40 Hz)", length(1.0));
      prm.add_parameter("frequency", shake.frequency, "Shaking frequency [Hz]", Patterns::Double(0.0, 1e6));
      prm.add_parameter("duration", shake.duration, "Shaking time after settling [s]", nonnegative());
      prm.add_parameter("window", shake.window, "Averaging window at the end of the shaking [s]", nonnegative());
      prm.add_parameter("sample_interval", shake.sample_interval, "Time between samples of the series in -o [s]",
                        nonnegative());
      prm.add_parameter("snapshot_interval", shake.snapshot_interval,
                        "Time between particle snapshots in -o (0: none) [s]", nonnegative());
      prm.leave_subsection();
    }

    /// deal.II's messages span several lines; ours are one line.
    std::string one_line(const dealii::ExceptionBase& e)
    {
      std::ostringstream info;
      e.print_info(info);
      return pdamp::one_line(info.str());
    }
  } // namespace

  struct ParameterFile::Impl
  {
    coupling::CaseParameters   values;
    ParameterHandler prm;
  };

  ParameterFile::ParameterFile()
    : impl_(std::make_unique<Impl>())
  {
    ParameterHandler& prm = impl_->prm;
    coupling::CaseParameters&   c   = impl_->values;
    declare_beam(prm, c.beam);
    declare_cavity(prm, c.cavity);
    declare_particles(prm, c.particles);
    declare_material(prm, c.material);
    declare_structure(prm, c.structure, c.solid);
    declare_run(prm, c);
    declare_scenes(prm, c.impact, c.shake);
  }

  ParameterFile::~ParameterFile() = default;

  void ParameterFile::parse_file(const std::string& path)
  {
    // A directory opens as a stream on Linux and reads as empty: that would silently run defaults.
    std::error_code error;
    std::ifstream   in(path);
    if (!std::filesystem::is_regular_file(path, error) || !in)
      throw UsageError("cannot read case file '" + path + "'");
    // The files a case names (start positions, mesh) are found beside it, wherever it is run
    // from, as in most input-deck tools: a relative path the file sets is taken from its directory.
    const std::pair<const char*, const char*> paths[] = {{"particles", "start_file"}, {"solid", "mesh_file"}};
    const auto value_of = [&](const char* section, const char* key) {
      impl_->prm.enter_subsection(section);
      std::string value = impl_->prm.get(key);
      impl_->prm.leave_subsection();
      return value;
    };
    std::vector<std::string> before;
    for (const auto& [section, key] : paths)
      before.push_back(value_of(section, key));
    try
    {
      impl_->prm.parse_input(in, path, "", false);
    }
    catch (const dealii::ExceptionBase& e)
    {
      throw UsageError(one_line(e));
    }
    const std::filesystem::path directory = std::filesystem::path(path).parent_path();
    for (std::size_t k = 0; k < std::size(paths); ++k)
    {
      const std::string value = value_of(paths[k].first, paths[k].second);
      if (value.empty() || value == before[k] || std::filesystem::path(value).is_absolute())
        continue;
      impl_->prm.enter_subsection(paths[k].first);
      impl_->prm.set(paths[k].second, (directory / value).lexically_normal().string());
      impl_->prm.leave_subsection();
    }
  }

  void ParameterFile::set(const std::string& assignment)
  {
    // A case file's value is one line, so an override is too (and the messages echo it).
    if (assignment.find_first_of("\n\r") != std::string::npos)
      throw UsageError("--set: an override must be one line, this one holds a line break");
    const auto eq = assignment.find('=');
    const auto slash = assignment.rfind('/', eq);
    if (eq == std::string::npos || slash == std::string::npos || slash == 0 || slash + 1 == eq)
      throw UsageError("--set '" + assignment + "': expected section/key=value");
    const std::string path  = assignment.substr(0, slash);
    const std::string key   = assignment.substr(slash + 1, eq - slash - 1);
    const std::string value = assignment.substr(eq + 1);

    // Enter the nested subsections; the guard leaves them whatever happens.
    struct Guard
    {
      ParameterHandler& prm;
      unsigned int      depth = 0;
      ~Guard()
      {
        for (; depth > 0; --depth)
          prm.leave_subsection();
      }
    } guard{impl_->prm};

    std::istringstream sections(path);
    for (std::string section; std::getline(sections, section, '/'); ++guard.depth)
    {
      if (!guard.prm.subsection_path_exists({section}))
        throw UsageError("--set '" + assignment + "': unknown section '" + path + "'");
      guard.prm.enter_subsection(section);
    }
    try
    {
      guard.prm.set(key, value);
    }
    catch (const dealii::ExceptionBase& e)
    {
      throw UsageError("--set '" + assignment + "': " + one_line(e));
    }
  }

  void ParameterFile::validate() const
  {
    try
    {
      impl_->values.validate();
    }
    catch (const std::invalid_argument& e)
    {
      throw UsageError(e.what());
    }
  }

  const coupling::CaseParameters& ParameterFile::values() const { return impl_->values; }

  void ParameterFile::print_prm(std::ostream& out) const
  {
    impl_->prm.print_parameters(out, ParameterHandler::PRM | ParameterHandler::KeepDeclarationOrder);
  }

  void ParameterFile::print_json(std::ostream& out) const
  {
    impl_->prm.print_parameters(out, ParameterHandler::JSON | ParameterHandler::KeepDeclarationOrder);
  }

  std::string ParameterFile::effective_prm() const
  {
    std::ostringstream out;
    impl_->prm.print_parameters(out, ParameterHandler::ShortPRM | ParameterHandler::KeepDeclarationOrder);
    return out.str();
  }
} // namespace pdamp
