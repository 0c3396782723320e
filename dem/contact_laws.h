#pragma once
/**
 * @file contact_laws.h
 * @brief The compositions pdamp uses (the only place they are spelled out,
 * docs/code-structure.md section 2).
 */
#include "dem/contact_law.h"
#include "dem/coulomb_sliding.h"
#include "dem/hertz_tsuji_normal.h"
#include "dem/mindlin_tangential.h"
#include "dem/olson_normal.h"

namespace pdamp::dem
{
  /// `olson`: eqs. 11-12 normal, eq. 13 sliding (Olson 2003).
  using OlsonLaw = ContactLaw<OlsonViscoelasticNormal, CoulombSliding>;
  /// `hertz-mindlin`: the peers' LAMMPS/LIGGGHTS law (bench/in.lammps; docs/benchmarks/README.md).
  using HertzMindlinLaw = ContactLaw<HertzTsujiNormal, MindlinTangential>;
} // namespace pdamp::dem
