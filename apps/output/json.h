#pragma once
/**
 * @file json.h
 * @brief The one small JSON writer behind every `--json` summary: a flat builder of one object,
 * values nested by adding another JsonObject. Non-finite numbers are written as null (JSON has
 * no NaN), so a diverged figure is visible as missing, never as a fake number.
 */
#include <string>
#include <vector>

namespace pdamp
{
  /** @brief A JSON object under construction; keys keep the order they were added in. */
  class JsonObject
  {
  public:
    JsonObject& add(const std::string& key, double value);
    JsonObject& add(const std::string& key, int value);
    JsonObject& add(const std::string& key, long long value);
    JsonObject& add(const std::string& key, unsigned long long value);
    JsonObject& add(const std::string& key, bool value);
    JsonObject& add(const std::string& key, const std::string& value);
    JsonObject& add(const std::string& key, const char* value);
    JsonObject& add(const std::string& key, const std::vector<double>& values);
    JsonObject& add(const std::string& key, const std::vector<std::string>& values);
    JsonObject& add(const std::string& key, const JsonObject& value);

    /** @brief The object as compact JSON text. */
    std::string str() const;

    /** @brief A string as a quoted, escaped JSON string. */
    static std::string quote(const std::string& text);

    /** @brief A number as JSON: shortest round-trip digits, null when not finite. */
    static std::string number(double value);

  private:
    JsonObject& add_raw(const std::string& key, const std::string& json);
    std::string body_;
  };
} // namespace pdamp
