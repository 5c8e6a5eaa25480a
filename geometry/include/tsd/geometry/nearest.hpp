#pragma once

#include <vector>

#include "tsd/core/vec2.hpp"

namespace tsd::geometry {

/// For every point, the indices of its `k` nearest other points (fewer when there are fewer),
/// nearest first, ties by index. A CGAL kd-tree: O(n log n + n·k log k).
std::vector<std::vector<std::size_t>> k_nearest(const std::vector<Vec2>& points, std::size_t k);

}  // namespace tsd::geometry
