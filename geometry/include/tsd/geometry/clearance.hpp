#pragma once
// Clearance queries against the walls of one workspace polygon (GEOS prepared geometries).

#include <memory>
#include <vector>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// How the erosion draws the region around a wall corner that pokes into the free space.
enum class CornerStyle {
  /// Arcs of radius clearance around the corner, as chords: the exact region to within
  /// tolerance(). For feasibility tests and the narrowest passage.
  kRound,
  /// Mitred (sharp) corners, bevelled where longer than twice the clearance: a little smaller
  /// than the exact region but with one vertex per corner, so a taut path through it turns once
  /// per corner instead of once per chord. For routes.
  kMitre,
};

/// The free space of one polygon eroded by a clearance: where the object's centre may be.
/// Built once per plan; queries are O(log n) on average.
class ClearanceMap {
 public:
  /// m: the ring is simplified by this much before eroding (simplify_polygon).
  static constexpr double kSimplify = 0.005;
  /// Of the clearance: a ring that simplifying by this much thins by more than a tenth is
  /// noise, and is eroded simplified by it, by the clearance plus it (conservative).
  static constexpr double kNoise = 0.05;

  /// Erodes `polygon` by `clearance_m` (≥ 0). Arcs around wall corners are drawn with
  /// `quadrant_segments` chords per quarter circle, the ring is first simplified by kSimplify,
  /// and GEOS simplifies it again by up to 1% of the distance, so the region may reach
  /// tolerance() nearer the walls than `clearance_m` (14 mm for the pallet at 16 chords), never
  /// less near. With CornerStyle::kMitre only the simplifications remain. A noisy ring (kNoise)
  /// is eroded, simplified by kNoise · clearance, by (1 + kNoise) · clearance.
  ClearanceMap(const PolygonData& polygon, double clearance_m, int quadrant_segments = 16,
               CornerStyle corners = CornerStyle::kRound);
  ~ClearanceMap();
  ClearanceMap(const ClearanceMap&) = delete;
  ClearanceMap& operator=(const ClearanceMap&) = delete;

  double clearance() const { return clearance_m_; }
  /// How much nearer the walls than clearance() the eroded region may reach, m:
  /// kSimplify + clearance · (0.01 + 1 − cos(π / (4 · quadrant_segments))) (round), without
  /// the cosine term for mitre.
  double tolerance() const { return tolerance_m_; }

  /// Distance from `p` to the nearest wall (outer ring or hole), m.
  double wall_distance(Vec2 p) const;
  /// Distance from segment ab to the nearest wall, m.
  double wall_distance(Vec2 a, Vec2 b) const;
  /// True when `p` is inside the polygon (not on a wall).
  bool inside(Vec2 p) const;
  /// True when the whole segment ab lies inside the polygon, off every wall, and at least
  /// clearance() − tolerance() from every wall.
  bool segment_clear(Vec2 a, Vec2 b) const;

  /// The eroded free space, one polygon per connected component, outer rings counter-clockwise.
  const std::vector<PolygonData>& components() const { return components_; }
  /// Index of the component that covers `p`, or -1.
  int component_of(Vec2 p) const;

 private:
  struct Impl;
  double clearance_m_;
  double tolerance_m_ = 0.0;
  std::vector<PolygonData> components_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tsd::geometry
