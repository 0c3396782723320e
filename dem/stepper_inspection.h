#pragma once
/**
 * @file stepper_inspection.h
 * @brief Test access to a GranularStepper's internals: its contact tables, a forced neighbour
 * rebuild and a reordering of its particles. Production code never needs them (the stepper
 * decides when to rebuild, and reorders by cell itself with StepperOptions::reorder_on_rebuild);
 * the tests use them to check that history survives both (docs/code-structure.md section 6).
 */
#include "dem/granular_stepper.h"

#include <cstdint>
#include <vector>

namespace pdamp::dem
{
  /** @brief Friend of GranularStepper: what the tests inspect or force. */
  struct StepperInspection
  {
    /** @brief Particle-particle contact table (keys, indices, history, trace). */
    template <class Law>
    static const ContactTable<typename Law::History>& pair_table(const GranularStepper<Law>& s) noexcept
    {
      return s.lists_.pairs();
    }

    /** @brief Particle-wall contact table. */
    template <class Law>
    static const ContactTable<typename Law::History>& wall_table(const GranularStepper<Law>& s) noexcept
    {
      return s.lists_.walls();
    }

    /** @brief Rebuild the neighbour lists now (history is carried over by key). */
    template <class Law>
    static void rebuild_neighbours(GranularStepper<Law>& s)
    {
      s.rebuild();
    }

    /**
     * @brief Reorder the particles (new index k = old new_to_old[k]) and rebuild; history kept.
     * @param[in] new_to_old a permutation of 0..n-1
     */
    template <class Law>
    static void reorder(GranularStepper<Law>& s, const std::vector<std::uint32_t>& new_to_old)
    {
      s.p_.permute(new_to_old);
      s.rebuild();
    }
  };
} // namespace pdamp::dem
