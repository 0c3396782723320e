#pragma once
// Cases shared by the solid tests.
#include "fem/parameters.h"
#include "fem/solid/solid_model.h"
#include "fem/structure_factory.h"

#include <map>
#include <memory>
#include <string>
#include <utility>

namespace pdamp::fem::test
{
  /** @brief The paper's scene (docs/design.md section 1) with a solid model. */
  inline StructureInputs solid_scene(const std::string& model = "solid-modal", unsigned int modes = 4)
  {
    StructureInputs c;
    c.structure.model = pdamp::parse_option<pdamp::fem::StructureModel>("structure/model", model);
    c.structure.modes = modes;
    return c;
  }

  /** @brief Solid options: generated mesh. */
  inline SolidParameters solid_options(unsigned int refinement, unsigned int degree = 2)
  {
    SolidParameters s;
    s.refinement = refinement;
    s.degree     = degree;
    return s;
  }

  /** @brief The scene's solid model, built once per (refinement, degree) per test process. */
  inline const SolidModel& scene_model(unsigned int refinement, unsigned int degree = 2)
  {
    static std::map<std::pair<unsigned int, unsigned int>, std::unique_ptr<SolidModel>> cache;
    auto& m = cache[{refinement, degree}];
    if (!m)
      m = std::make_unique<SolidModel>(solid_scene(), solid_options(refinement, degree));
    return *m;
  }

  /** @brief The EB beam's first frequencies for the scene (40 elements: converged to 1e-7). */
  inline Eigen::VectorXd eb_frequencies_hz(const StructureInputs& c)
  {
    StructureInputs eb   = c;
    eb.structure.model = pdamp::fem::StructureModel::eb;
    eb.structure.modes = 4;
    eb.beam.elements   = 40;
    return describe_modes(eb).modes.frequencies_hz();
  }
} // namespace pdamp::fem::test
