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
} // namespace pdamp::dem
