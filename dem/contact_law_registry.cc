#include "dem/contact_law_registry.h"

#include "dem/granular_stepper_impl.h"

namespace pdamp::dem
{
  // The stepper of each row, instantiated here beside its row (the tests build them directly).
  template class GranularStepper<OlsonLaw>;
  template class GranularStepper<HertzMindlinLaw>;

  namespace
  {
    template <class Law>
    std::unique_ptr<DemStepper> create(Particles particles, const StepperSetup& setup)
    {
      return std::make_unique<GranularStepper<Law>>(std::move(particles), setup);
    }
  } // namespace

  const std::vector<ContactLawEntry>& contact_law_registry()
  {
    static const std::vector<ContactLawEntry> table = {
      {"olson", &create<OlsonLaw>, &olson_step_envelope,
       "Lee-Radok viscoelastic Hertz (Olson 2003 eqs. 11-12) + Coulomb sliding (eq. 13)"},
      {"hertz-mindlin", &create<HertzMindlinLaw>, &hertz_mindlin_step_envelope,
       "Hertz + Tsuji damping from restitution + Mindlin spring with Coulomb limit (peers' law)"},
    };
    return table;
  }

  const ContactLawEntry* find_contact_law(const std::string& name)
  {
    for (const ContactLawEntry& e : contact_law_registry())
      if (name == e.name)
        return &e;
    return nullptr;
  }

  std::string contact_law_keywords(const char* separator)
  {
    std::string text;
    for (const ContactLawEntry& e : contact_law_registry())
      text += (text.empty() ? "" : separator) + std::string(e.name);
    return text;
  }

  std::string contact_law_help()
  {
    std::string text;
    for (const ContactLawEntry& e : contact_law_registry())
      text += (text.empty() ? "" : "; ") + std::string(e.name) + ": " + e.description;
    return text;
  }

  std::unique_ptr<DemStepper> make_stepper(Particles particles, const StepperSetup& setup)
  {
    setup.material.validate(); // rejects a name the registry does not hold
    return find_contact_law(setup.material.contact_law)->create(std::move(particles), setup);
  }

  double smallest_sphere_collision_time(const Particles& fill, const StepperSetup& setup, const double speed)
  {
    if (fill.size() == 0)
      throw std::invalid_argument("smallest_sphere_collision_time: a fill without spheres");
    std::uint32_t s = 0;
    for (std::uint32_t i = 1; i < fill.size(); ++i)
      if (fill.radius[i] < fill.radius[s])
        s = i;
    // The sphere as it is (its own mass: a start file's densities may differ from the material's).
    Particles one;
    one.position_world = {fill.position_world[s]};
    one.velocity_world = {fill.velocity_world[s]};
    one.omega_world    = {fill.omega_world[s]};
    one.force_world    = {Eigen::Vector3d::Zero()};
    one.torque_world   = {Eigen::Vector3d::Zero()};
    one.radius         = {fill.radius[s]};
    one.inv_mass       = {fill.inv_mass[s]};
    one.inv_inertia    = {fill.inv_inertia[s]};
    one.id             = {0};
    return make_stepper(std::move(one), setup)->collision_time(speed);
  }
} // namespace pdamp::dem
