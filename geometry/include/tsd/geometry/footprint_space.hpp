#pragma once
// The object's real footprint against the walls: a rectangle at a pose (x, y, θ), not the disc
// the clearance maps use, so a 1.2 × 0.8 m pallet fits a 1.0 m door lengthwise (issue 15).

#include <array>
#include <memory>

#include "tsd/core/pose.hpp"
#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// A rectangle, `length_m` along the pose's heading by `width_m` across, every side grown by
/// `margin_m`, tested against the walls of one polygon with GEOS's prepared geometry: exact
/// predicates, no grid.
class FootprintSpace {
 public:
  /// Throws Error(kUsage) unless length and width are > 0 and the margin ≥ 0, all finite.
  FootprintSpace(const PolygonData& polygon, double length_m, double width_m, double margin_m);
  ~FootprintSpace();
  FootprintSpace(const FootprintSpace&) = delete;
  FootprintSpace& operator=(const FootprintSpace&) = delete;

  /// The grown rectangle's corners at `pose`, grown `extra_m` more, counter-clockwise.
  std::array<Vec2, 4> corners(const Pose& pose, double extra_m = 0.0) const;
  /// True when the grown rectangle at `pose` (grown `extra_m` more) lies inside the free space,
  /// touching no wall.
  bool pose_free(const Pose& pose, double extra_m = 0.0) const;
  /// True when every pose on the way from `a` to `b` — x and y linear, θ turning the shorter
  /// way, both at once — is free: poses are tested at steps over which no point of the
  /// rectangle moves more than `step_m`, each grown by step_m / 2, so no pose between two tests
  /// can reach a wall.
  bool motion_free(const Pose& a, const Pose& b, double step_m = 0.01) const;
  /// The same with each tested rectangle grown by `grow_m` (≥ step_m / 2) instead: with
  /// grow_m = step_m, every pose between a and b is free grown by step_m / 2 — so any finer test
  /// of the same motion, at any poses, also passes.
  bool motion_free(const Pose& a, const Pose& b, double step_m, double grow_m) const;

  double length_m() const { return length_m_; }
  double width_m() const { return width_m_; }
  double margin_m() const { return margin_m_; }
  /// Half the grown rectangle's diagonal, m: how far a corner is from the centre.
  double radius_m() const;

 private:
  struct Impl;
  double length_m_;
  double width_m_;
  double margin_m_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsd::geometry
