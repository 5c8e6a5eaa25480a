#pragma once
// Signs that a map's coordinates are not metres.

#include <optional>
#include <string>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// Maps that span more than this are most likely drawn in millimetres, m.
inline constexpr double kMaxPlausibleSpan = 2000.0;
/// Maps whose narrowest passage is wider than this, more than ten times a 1.2 m pallet, are
/// most likely drawn in decimetres or centimetres, m.
inline constexpr double kMaxPlausibleNarrowest = 12.0;
/// Passages are looked for from this wide, m: narrower ones need not be seen to tell metres
/// from decimetres, and a start this coarse keeps noisy rings cheap.
inline constexpr double kNarrowestSearchedFrom = 1.0;

/// A warning that `map`'s coordinates are probably not metres — it spans more than
/// kMaxPlausibleSpan, or its narrowest passage (over its parts, narrowest_passage_m) is wider
/// than kMaxPlausibleNarrowest — or none (also when GEOS cannot erode the map: a warning never
/// stops a run). Precondition: at least one vertex.
std::optional<std::string> units_warning(const Map& map);

}  // namespace tsd::geometry
