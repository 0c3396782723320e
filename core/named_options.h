#pragma once
/**
 * @file named_options.h
 * @brief Keyword options as enums: each option enum E declares its keywords once, in a function
 * `option_names(E)` beside it (found by argument-dependent lookup) returning an array of
 * {value, keyword}. The parameter-file pattern (`a|b`), the help's list ("a or b") and the one
 * parse from text are all built from that table, so a keyword is spelled in one place and a
 * string is compared only when an input is read.
 */
#include "core/invalid_parameter.h"

#include <string>

namespace pdamp
{
  /** @brief One row of an option table. */
  template <typename E>
  struct NamedOption
  {
    E           value;   ///< the enum value
    const char* keyword; ///< its spelling in case files and on the command line
  };

  /** @brief The keyword of an option value (the table's row for it). */
  template <typename E>
  const char* option_keyword(const E value)
  {
    for (const NamedOption<E>& o : option_names(E{}))
      if (o.value == value)
        return o.keyword;
    return "?"; // unreachable for a value of the table
  }

  /** @brief The keywords joined by `separator`, in table order (e.g. "|" for a pattern). */
  template <typename E>
  std::string option_keywords(const char* separator)
  {
    std::string text;
    for (const NamedOption<E>& o : option_names(E{}))
      text += (text.empty() ? "" : separator) + std::string(o.keyword);
    return text;
  }

  /**
   * @brief The option named by `text`.
   * @param[in] entry `section/key`, for the message
   * @param[in] text  the keyword read
   * @throws std::invalid_argument `entry = text: must be a|b` if no row has that keyword
   */
  template <typename E>
  E parse_option(const char* entry, const std::string& text)
  {
    for (const NamedOption<E>& o : option_names(E{}))
      if (text == o.keyword)
        return o.value;
    const std::string why = "must be one of " + option_keywords<E>(", ");
    reject_parameter(entry, text, why.c_str());
  }
} // namespace pdamp
