#pragma once
/**
 * @file parameter_file.h
 * @brief The case file: deal.II ParameterHandler declarations of every section (docs/design.md
 * section 6), parsing of `CASE.prm`, `--set section/key=value` overrides and output as `.prm`
 * or JSON. deal.II stays behind a pointer so that only parameter_file.cc compiles its headers.
 */
#include "core/errors.h"
#include "coupling/case_parameters.h"

#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace pdamp
{
  /**
   * @brief Declared parameters bound to a coupling::CaseParameters.
   *
   * Precedence: built-in defaults, then the case file, then `--set` overrides in the order
   * given. Every failure (unreadable file, unknown entry, value outside its pattern, malformed
   * override, a validate() rejection) throws UsageError with one line naming entry and value.
   */
  class ParameterFile
  {
  public:
    ParameterFile();
    ~ParameterFile();
    ParameterFile(const ParameterFile&)            = delete;
    ParameterFile& operator=(const ParameterFile&) = delete;

    /** @brief Read a `.prm` case file; entries it does not mention keep their values. */
    void parse_file(const std::string& path);

    /** @brief Apply one override `section/key=value` (subsections nest with further `/`). */
    void set(const std::string& assignment);

    /** @brief Validate every section and the relations between them (throws UsageError). */
    void validate() const;

    /** @brief The parsed values. */
    const coupling::CaseParameters& values() const;

    /** @brief Every entry with its value, default, pattern and help, as a re-readable `.prm`. */
    void print_prm(std::ostream& out) const;

    /** @brief Every entry with value, default, pattern and help as one JSON object. */
    void print_json(std::ostream& out) const;

    /** @brief The effective values only, as a compact `.prm` (stored in every results file). */
    std::string effective_prm() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
  };
} // namespace pdamp
