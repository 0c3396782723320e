#include "dem/contact_law_registry.h"

#include "dem/granular_stepper.h"

namespace pdamp::dem
{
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
      {"olson", &create<OlsonLaw>,
       "Lee-Radok viscoelastic Hertz (Olson 2003 eqs. 11-12) + Coulomb sliding (eq. 13)"},
      {"hertz-mindlin", &create<HertzMindlinLaw>,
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
