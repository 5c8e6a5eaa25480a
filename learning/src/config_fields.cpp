#include "tsd/learning/config_fields.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <type_traits>

#include "tsd/core/error.hpp"

namespace tsd::learning {

namespace {

[[noreturn]] void refuse(const std::string& name, const std::string& value, const char* rule) {
  throw Error(ErrorKind::kUsage, "--set " + name, std::string(rule) + ", got '" + value + "'");
}

template <class Int>
Int parse_int(const std::string& name, const std::string& text) {
  Int v{};
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(text.data(), end, v);
  if (text.empty() || ec != std::errc() || p != end) refuse(name, text, "must be an integer");
  return v;
}

double parse_real(const std::string& name, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    refuse(name, text, "must be a finite number");
  }
  return v;
}

template <class T>
void parse_into(const std::string& name, const std::string& text, T& field) {
  if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "1") {
      field = true;
    } else if (text == "false" || text == "0") {
      field = false;
    } else {
      refuse(name, text, "must be true or false");
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    const double v = parse_real(name, text);
    if (!std::isfinite(static_cast<T>(v))) refuse(name, text, "is out of range");
    field = static_cast<T>(v);
  } else if constexpr (std::is_integral_v<T>) {
    field = parse_int<T>(name, text);
  } else {  // std::vector<int>: widths joined by commas
    T widths;
    std::size_t from = 0;
    for (;;) {
      const std::size_t comma = text.find(',', from);
      widths.push_back(parse_int<int>(name, text.substr(from, comma - from)));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    field = widths;
  }
}

}  // namespace

void set_field(TrainConfig& config, const std::string& name, const std::string& value) {
  if (name == "network.inputs" || name == "network.outputs") {
    refuse(name, value, "is the environment's (its observation and action counts)");
  }
  bool found = false;
  std::string names;
  for_each_field(config, [&](const char* field_name, auto& field) {
    names += names.empty() ? "" : ", ";
    names += field_name;
    if (name == field_name) {
      parse_into(name, value, field);
      found = true;
    }
  });
  if (!found) {
    throw Error(ErrorKind::kUsage, "--set",
                "no training field '" + name + "' (fields: " + names + ")");
  }
}

void set_field(TrainConfig& config, const std::string& assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error(ErrorKind::kUsage, "--set", "must be NAME=VALUE, got '" + assignment + "'");
  }
  set_field(config, assignment.substr(0, eq), assignment.substr(eq + 1));
}

}  // namespace tsd::learning
