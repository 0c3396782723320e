#include "apps/session/platform_info.h"

namespace pdamp::platform_info
{
  std::string compiler()
  {
#if defined(__clang__)
    return "Clang " + std::to_string(__clang_major__) + "." + std::to_string(__clang_minor__) + "." +
           std::to_string(__clang_patchlevel__);
#elif defined(__GNUC__)
    return "GCC " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
           std::to_string(__GNUC_PATCHLEVEL__);
#else
    return "unknown";
#endif
  }

  std::string cpu_features()
  {
#if (defined(__GNUC__) || defined(__clang__)) && defined(__x86_64__)
    __builtin_cpu_init();
    std::string out = "x86-64";
    if (__builtin_cpu_supports("sse4.2"))
      out += " sse4.2";
    if (__builtin_cpu_supports("avx"))
      out += " avx";
    if (__builtin_cpu_supports("avx2"))
      out += " avx2";
    if (__builtin_cpu_supports("fma"))
      out += " fma";
    if (__builtin_cpu_supports("avx512f"))
      out += " avx512f";
    return out;
#elif defined(__aarch64__)
    return "aarch64";
#else
    return "unknown";
#endif
  }

  std::string kernel_clone()
  {
    // The same condition as PDAMP_KERNEL_CLONES (dem/kernel_clones.h): GCC on x86-64 builds the
    // clones, and the loader's resolver picks avx2 exactly when the CPU supports it.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") ? "avx2" : "default";
#else
    return "none";
#endif
  }
} // namespace pdamp::platform_info
