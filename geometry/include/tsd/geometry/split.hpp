#pragma once
// Algorithm 3 of Eoh (2023), task space decomposition: split a line longer than L_max^w.

#include <vector>

#include "tsd/core/vec2.hpp"

namespace tsd::geometry {

/// How a long leg is cut.
enum class SplitRule {
  /// The paper's Algorithm 3: p_via at L_max^w from the current start, recurse on the rest, so
  /// a 10 m line at L_max 4 becomes legs of 4, 4 and 2 m.
  kPaper,
  /// Our default: ceil(d / L_max) legs of equal length (10 m at 4 → three of 3.33 m), so no
  /// short last leg where the policy must stop the object after a tiny push.
  kEven,
};

/// Points strictly between `a` and `b` that cut the segment into legs of at most `lmax_m`,
/// in order from a to b (`b` itself is not included). Empty when |ab| <= lmax_m.
/// Each point is constructed exactly (EPECK) on the segment and its leg verified ≤ lmax_m in
/// exact arithmetic before rounding to double. Precondition: lmax_m > 0 and finite.
std::vector<Vec2> split_segment(Vec2 a, Vec2 b, double lmax_m, SplitRule rule);

}  // namespace tsd::geometry
