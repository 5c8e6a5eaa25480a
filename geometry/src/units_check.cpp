#include "tsd/geometry/units_check.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "tsd/core/error.hpp"
#include "tsd/geometry/passage.hpp"

namespace tsd::geometry {

std::optional<std::string> units_warning(const Map& map) {
  const Box b = bounding_box(map);
  const double span = std::max(b.max.x - b.min.x, b.max.y - b.min.y);
  if (span > kMaxPlausibleSpan) {
    return fmt::format(
        "the map spans {:.1f} km; its coordinates are read as metres (a plan in "
        "millimetres needs scaling by 0.001)",
        span / 1000);
  }
  if (!(span > kNarrowestSearchedFrom)) return std::nullopt;
  // The ladder alone first: a passage it finds within kMaxPlausibleNarrowest settles it (the
  // usual map, in metres); only a map that may be warned about is searched to within 1 %.
  std::optional<double> narrowest;
  try {
    for (const PolygonData& part : map.parts) {
      const double up_to = narrowest.value_or(span);
      const auto rung = narrowest_passage_m(part, kNarrowestSearchedFrom, up_to, false);
      if (!rung) continue;
      if (*rung <= kMaxPlausibleNarrowest) return std::nullopt;
      narrowest = narrowest_passage_m(part, kNarrowestSearchedFrom, *rung).value_or(*rung);
    }
  } catch (const Error& e) {
    if (e.kind() != ErrorKind::kInternal) throw;
    return std::nullopt;  // GEOS could not erode it: no sign either way
  }
  if (narrowest && *narrowest > kMaxPlausibleNarrowest) {
    return fmt::format(
        "the map's narrowest passage is {:.1f} m wide, more than ten times a 1.2 m pallet's "
        "length; its coordinates are read as metres (a plan in decimetres needs scaling by 0.1)",
        *narrowest);
  }
  return std::nullopt;
}

}  // namespace tsd::geometry
