#include "tsd/geometry/midpoints.hpp"

#include <algorithm>

#include "kd_tree.hpp"

namespace tsd::geometry {
namespace {

using detail::Epick;
using Point = Epick::Point_2;

using detail::IndexToPoint;
using Traits = detail::KdTraits;
using Distance = detail::KdDistance;
using Search = detail::KdSearch;
using Tree = detail::KdTree;

/// Neighbours fetched per query. Ties among more than this many equidistant outer vertices are
/// broken among the fetched ones only; real maps never have that many.
constexpr std::size_t kCandidates = 8;
/// With a filter, the search widens ×4 up to this many candidates, so a map whose midpoints
/// are all rejected (a comb of slots too narrow for the pallet) costs O(I · 128), not O(I · O).
constexpr std::size_t kMaxCandidates = 128;

}  // namespace

std::vector<Midpoint> generate_midpoints(const std::vector<Vec2>& inner,
                                         const std::vector<Vec2>& outer,
                                         const MidpointFilter& admissible) {
  std::vector<Midpoint> mids;
  if (inner.empty() || outer.empty()) return mids;
  std::vector<Point> outer_pts;
  outer_pts.reserve(outer.size());
  for (Vec2 p : outer) outer_pts.push_back(detail::to_epick(p));
  const IndexToPoint pmap{&outer_pts};
  std::vector<std::size_t> ids(outer.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  Tree tree(ids.begin(), ids.end(), Tree::Splitter(), Traits(pmap));
  tree.build();

  mids.reserve(inner.size());
  for (std::size_t i = 0; i < inner.size(); ++i) {
    // Lines 3–8: the nearest outer vertex. The kd-tree returns candidates in floating order;
    // they are ranked by exact distance comparison, ties to the lowest index. With a filter the
    // search widens until a candidate passes or every outer vertex was tried.
    const Point q = detail::to_epick(inner[i]);
    for (std::size_t k = kCandidates;; k *= 4) {
      const auto want = static_cast<unsigned>(std::min(k, outer.size()));
      std::vector<std::size_t> found;
      for (const auto& hit : Search(tree, q, want, 0, true, Distance(pmap))) {
        found.push_back(hit.first);
      }
      std::sort(found.begin(), found.end(), [&](std::size_t a, std::size_t b) {
        const CGAL::Comparison_result c =
            CGAL::compare_distance_to_point(q, outer_pts[a], outer_pts[b]);
        return c == CGAL::SMALLER || (c == CGAL::EQUAL && a < b);
      });
      bool done = false;
      for (std::size_t j : found) {
        // Lines 9–11: the midpoint of the pair, constructed exactly.
        const Vec2 m =
            detail::to_vec2(CGAL::midpoint(detail::to_epeck(inner[i]), detail::to_epeck(outer[j])));
        if (!admissible || admissible(m)) {
          mids.push_back({m, i, j});
          done = true;
          break;
        }
      }
      if (done || !admissible || want == outer.size() || k >= kMaxCandidates) break;
    }
  }
  return mids;
}

std::vector<Midpoint> generate_midpoints(const Workspace& workspace,
                                         const MidpointFilter& admissible) {
  std::vector<Vec2> inner;
  std::vector<Vec2> outer;
  for (const ClassifiedVertex& v : workspace.classify_vertices()) {
    if (v.kind == VertexKind::kInner) inner.push_back(v.p);
    if (v.kind == VertexKind::kOuter) outer.push_back(v.p);
  }
  return generate_midpoints(inner, outer, admissible);
}

}  // namespace tsd::geometry
