#include "apps/output/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace pdamp
{
  std::string JsonObject::quote(const std::string& text)
  {
    std::string out = "\"";
    for (const char c : text)
    {
      switch (c)
      {
        case '"': out += "\\\""; break;
        case '\\': out += "\\\\"; break;
        case '\n': out += "\\n"; break;
        case '\t': out += "\\t"; break;
        case '\r': out += "\\r"; break;
        default:
          if (static_cast<unsigned char>(c) < 0x20)
          {
            char buffer[8];
            std::snprintf(buffer, sizeof buffer, "\\u%04x", static_cast<unsigned int>(c));
            out += buffer;
          }
          else
            out += c;
      }
    }
    return out + "\"";
  }

  std::string JsonObject::number(const double value)
  {
    if (!std::isfinite(value))
      return "null";
    // 17 significant digits round-trip any double; shorter when exact.
    char buffer[32];
    for (int digits = 15; digits <= 17; ++digits)
    {
      std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
      if (std::strtod(buffer, nullptr) == value)
        break;
    }
    return buffer;
  }

  JsonObject& JsonObject::add_raw(const std::string& key, const std::string& json)
  {
    if (!body_.empty())
      body_ += ',';
    body_ += quote(key) + ':' + json;
    return *this;
  }

  JsonObject& JsonObject::add(const std::string& key, const double value) { return add_raw(key, number(value)); }
  JsonObject& JsonObject::add(const std::string& key, const int value) { return add_raw(key, std::to_string(value)); }
  JsonObject& JsonObject::add(const std::string& key, const long long value)
  {
    return add_raw(key, std::to_string(value));
  }
  JsonObject& JsonObject::add(const std::string& key, const unsigned long long value)
  {
    return add_raw(key, std::to_string(value));
  }
  JsonObject& JsonObject::add(const std::string& key, const bool value) { return add_raw(key, value ? "true" : "false"); }
  JsonObject& JsonObject::add(const std::string& key, const std::string& value) { return add_raw(key, quote(value)); }
  JsonObject& JsonObject::add(const std::string& key, const char* value) { return add_raw(key, quote(value)); }
  JsonObject& JsonObject::add(const std::string& key, const JsonObject& value) { return add_raw(key, value.str()); }

  JsonObject& JsonObject::add(const std::string& key, const std::vector<double>& values)
  {
    std::string list = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
      list += (i > 0 ? "," : "") + number(values[i]);
    return add_raw(key, list + "]");
  }

  JsonObject& JsonObject::add(const std::string& key, const std::vector<std::string>& values)
  {
    std::string list = "[";
    for (std::size_t i = 0; i < values.size(); ++i)
      list += (i > 0 ? "," : "") + quote(values[i]);
    return add_raw(key, list + "]");
  }

  std::string JsonObject::str() const { return "{" + body_ + "}"; }
} // namespace pdamp
