#pragma once
/**
 * @file build_info.h
 * @brief Facts baked in at build time (written by cmake/ into build_info.cc on every build, so
 * the commit and dirty flag are those of the sources actually compiled).
 */
namespace pdamp::build_info
{
  const char* version();    ///< project version, e.g. "0.1.0"
  const char* git_commit(); ///< full commit hash, or "unknown" outside a git checkout
  bool        git_dirty();  ///< true when tracked files differed from the commit at build time
  const char* build_type(); ///< CMAKE_BUILD_TYPE, e.g. "Release"
} // namespace pdamp::build_info
