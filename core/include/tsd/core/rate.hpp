#pragma once
// Success counts as people read them: "197/200 (0.985)", not a rate rounded to 0.98.

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <string>

namespace tsd {

/// "k/n (r)": r with two decimals, or three when the third is not 0 (k/200 is exact then).
inline std::string format_successes(std::size_t k, std::size_t n) {
  if (n == 0) return "0/0 (-)";
  const double r = static_cast<double>(k) / static_cast<double>(n);
  const long thousandths = std::lround(r * 1000);
  return thousandths % 10 == 0 ? fmt::format("{}/{} ({:.2f})", k, n, thousandths / 1000.0)
                               : fmt::format("{}/{} ({:.3f})", k, n, thousandths / 1000.0);
}

}  // namespace tsd
