#pragma once
// Integers read from JSON files (model.json, summaries), range-checked before any cast or
// allocation: a number out of range is bad input, not a wrapped value.

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>

#include "tsd/core/error.hpp"

namespace tsd {

/// `v` (an nlohmann::json value) as an integer in [lo, hi]. Throws Error(kInvalidData, naming
/// `source` and `what`) when it is not a number, has a fraction, or lies outside the range.
template <typename Int, typename Json>
Int json_int(const Json& v, const std::string& what, Int lo, Int hi, const std::string& source) {
  auto refuse = [&](const std::string& got) {
    return Error(
        ErrorKind::kInvalidData, source,
        fmt::format("corrupt: {} must be an integer in [{}, {}], got {}", what, lo, hi, got));
  };
  if (v.is_number_unsigned()) {
    const auto u = v.template get<std::uint64_t>();
    if (std::cmp_less(u, lo) || std::cmp_greater(u, hi)) throw refuse(std::to_string(u));
    return static_cast<Int>(u);
  }
  if (v.is_number_integer()) {
    const auto i = v.template get<std::int64_t>();
    if (std::cmp_less(i, lo) || std::cmp_greater(i, hi)) throw refuse(std::to_string(i));
    return static_cast<Int>(i);
  }
  if (v.is_number_float()) {
    const double d = v.template get<double>();
    // Below 2^digits as well: double(hi) rounds up to it for 64-bit types, where a cast is UB.
    const double top = std::ldexp(1.0, std::numeric_limits<Int>::digits);
    if (!(d >= static_cast<double>(lo) && d <= static_cast<double>(hi) && d < top) ||
        d != std::floor(d)) {
      throw refuse(fmt::format("{}", d));
    }
    return static_cast<Int>(d);
  }
  throw refuse(v.dump());
}

}  // namespace tsd
