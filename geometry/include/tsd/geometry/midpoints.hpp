#pragma once
// Algorithm 2 of Eoh (2023): midpoints between each inner vertex and its nearest outer vertex.

#include <functional>
#include <vector>

#include "tsd/geometry/workspace.hpp"

namespace tsd::geometry {

/// One midpoint p_mid^k and the vertex pair it was made from.
struct Midpoint {
  Vec2 p;                 ///< m, rounded from the exact midpoint
  std::size_t inner = 0;  ///< index into the inner-vertex list passed in
  std::size_t outer = 0;  ///< index into the outer-vertex list passed in
};

/// Which midpoints may be used: given a candidate midpoint, true to accept it.
using MidpointFilter = std::function<bool(Vec2 midpoint)>;

/// Algorithm 2. For every inner vertex (lines 3–5: distances to all outer vertices) picks the
/// nearest outer vertex (lines 6–8; ties go to the lowest outer index) and constructs the
/// midpoint of the pair exactly in EPECK, rounding to double only for the result (lines 9–11).
/// Returns P_mid in the order of `inner` (line 12). Empty when either list is empty.
/// With `admissible`, the nearest outer vertex (of the 128 nearest) whose midpoint it accepts is
/// taken instead, and inner vertices with no admissible partner give no midpoint. The planner
/// accepts only midpoints the pallet can occupy, so a pair along one wall, whose midpoint lies
/// on that wall, does not leave a gap in the corridor's spine (docs/paper-mapping.md).
/// Complexity: O((I + O) log O) with a kd-tree instead of the paper's O(I·O) table; the
/// chosen pairs are the same.
std::vector<Midpoint> generate_midpoints(const std::vector<Vec2>& inner,
                                         const std::vector<Vec2>& outer,
                                         const MidpointFilter& admissible = {});

/// Convenience: classifies the workspace and runs Algorithm 2 on its inner and outer vertices.
std::vector<Midpoint> generate_midpoints(const Workspace& workspace,
                                         const MidpointFilter& admissible = {});

}  // namespace tsd::geometry
