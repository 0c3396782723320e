#pragma once
/**
 * @file case_parameters.h
 * @brief Every section of a case file gathered in one plain struct (no deal.II here), so that
 * subcommands take what they need and the parameter-file glue fills it.
 */
#include "coupling/parameters.h"
#include "dem/parameters.h"
#include "fem/parameters.h"

namespace pdamp::coupling
{
  /** @brief The full parameter set of one run; defaults are the paper's scene (docs/design.md
   * section 1). */
  struct CaseParameters
  {
    fem::BeamParameters          beam;
    fem::CavityParameters        cavity;
    dem::ParticlesParameters     particles;
    dem::MaterialParameters      material;
    fem::StructureParameters     structure;
    fem::SolidParameters         solid;
    coupling::DriveParameters    drive;
    coupling::TimeParameters     time;
    coupling::SteadyParameters   steady;
    coupling::SweepParameters    sweep;
    dem::ImpactParameters        impact;
    dem::ShakeParameters         shake;
    CharacterizeParameters       characterize;

    /** @brief Each section's validate(), then the checks across sections; throws std::invalid_argument. */
    void validate() const;
  };
} // namespace pdamp::coupling
