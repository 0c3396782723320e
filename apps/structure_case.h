#pragma once
/**
 * @file structure_case.h
 * @brief From a case's parameters to the structure model's inputs, shared by the subcommands that
 * build a structure (`modes`, `run`).
 */
#include "apps/case_parameters.h"
#include "fem/structure_factory.h"

namespace pdamp
{
  /** @brief The structure sections of a case; no added mass (the particles are simulated). */
  inline fem::StructureCase structure_case(const CaseParameters& p)
  {
    fem::StructureCase c;
    c.beam           = p.beam;
    c.cavity         = p.cavity;
    c.structure      = p.structure;
    c.drive_location = p.drive.location;
    return c;
  }
} // namespace pdamp
