#pragma once
// Rectangle footprints in plain geometry, for placing bodies before any physics runs.

#include <array>
#include <vector>

#include "tsd/core/pose.hpp"

namespace tsd::sim::detail {

/// Corners of a length × width rectangle at `pose`, counter-clockwise.
std::array<Vec2, 4> corners(Pose pose, double length, double width);

/// True when two rectangles, each grown by margin/2 on every side, overlap (separating axes).
bool overlap(Pose a, double la, double wa, Pose b, double lb, double wb, double margin);

/// Half-extent of a length × width rectangle at heading `theta` along unit direction `u`.
double extent_along(double theta, double length, double width, Vec2 u);

/// Distance from the centre of a length × width rectangle at heading `theta` to its boundary
/// along unit direction `u` (where a ray from the centre leaves it).
double ray_exit(double theta, double length, double width, Vec2 u);

/// True when `p` is inside the area the rings bound (even–odd over all rings: inside the outer
/// ring and outside every hole).
bool inside(const std::vector<Ring>& rings, Vec2 p);

/// Whether segment ab crosses no edge of the rings (touching counts as crossing).
bool sees(const std::vector<Ring>& rings, Vec2 a, Vec2 b);

/// Whether `p` is inside the rings (as `inside`) and at least `gap` from every edge of them.
bool clear_inside(const std::vector<Ring>& rings, Vec2 p, double gap);

}  // namespace tsd::sim::detail
