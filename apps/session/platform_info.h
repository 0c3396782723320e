#pragma once
/**
 * @file platform_info.h
 * @brief What a result depends on besides its inputs and sources (for reproducibility):
 * the compiler that built the program, the CPU features it runs with and the kernel clone the
 * loader picks for them (dem/kernel_clones.h: the contact and step kernels exist as a generic
 * and an AVX2 build, the same bits by construction, different speed). Recorded in every results
 * file (apps/output/results_file.h) and printed by `pdamp --version`.
 */
#include <string>

namespace pdamp::platform_info
{
  /** @brief e.g. "GCC 12.2.0" or "Clang 14.0.6" (the compiler of this translation unit, i.e. of the build). */
  std::string compiler();
  /** @brief The x86-64 features the kernels care about, e.g. "x86-64 sse4.2 avx avx2 fma"; other CPUs: the architecture. */
  std::string cpu_features();
  /** @brief The clone of the multi-versioned kernels this CPU runs: "avx2", "default" or "none" (not built with clones). */
  std::string kernel_clone();
} // namespace pdamp::platform_info
