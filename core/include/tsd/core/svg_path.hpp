#pragma once
// Rings as the `d` of one SVG path (holes cut out with fill-rule evenodd).

#include <fmt/format.h>

#include <string>
#include <vector>

#include "tsd/core/vec2.hpp"

namespace tsd {

/// "M x,y L x,y … Z" for every ring, map coordinates turned into pixels by `to_x` and `to_y`.
template <typename ToX, typename ToY>
std::string svg_rings_path(const std::vector<Ring>& rings, ToX to_x, ToY to_y) {
  std::string d;
  for (const Ring& r : rings) {
    d += "M";
    for (std::size_t i = 0; i < r.size(); ++i) {
      d += fmt::format("{}{:.2f},{:.2f}", i ? " L" : "", to_x(r[i].x), to_y(r[i].y));
    }
    d += " Z ";
  }
  return d;
}

}  // namespace tsd
