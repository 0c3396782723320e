#pragma once
/**
 * @file kernel_clones.h
 * @brief PDAMP_KERNEL_CLONES: on x86-64 with GCC, compile a kernel twice (generic and AVX2) and
 * let the loader pick the one the CPU runs (function multi-versioning). AVX2 here does not imply
 * FMA, so neither clone contracts a*b+c: both give the same bits. Use it only in the kernels'
 * own translation units (dem/step_kernels.cc, dem/contact_kernels.cc).
 */
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define PDAMP_KERNEL_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define PDAMP_KERNEL_CLONES
#endif
