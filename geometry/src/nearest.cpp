#include "tsd/geometry/nearest.hpp"

#include <algorithm>
#include <numeric>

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

}  // namespace

std::vector<std::vector<std::size_t>> k_nearest(const std::vector<Vec2>& points, std::size_t k) {
  std::vector<std::vector<std::size_t>> out(points.size());
  if (points.size() < 2 || k == 0) return out;
  std::vector<Point> pts;
  pts.reserve(points.size());
  for (Vec2 p : points) pts.push_back(detail::to_epick(p));
  const IndexToPoint pmap{&pts};
  std::vector<std::size_t> ids(points.size());
  std::iota(ids.begin(), ids.end(), std::size_t{0});
  Search::Tree tree(ids.begin(), ids.end(), Search::Tree::Splitter(), Traits(pmap));
  tree.build();
  const auto want = static_cast<unsigned>(std::min(k + 1, points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::vector<std::pair<double, std::size_t>> found;
    Search search(tree, pts[i], want, 0, true, Distance(pmap));
    for (const auto& [j, d2] : search) {
      if (j != i) found.emplace_back(d2, j);
    }
    std::sort(found.begin(), found.end());
    if (found.size() > k) found.resize(k);
    for (const auto& f : found) out[i].push_back(f.second);
  }
  return out;
}

}  // namespace tsd::geometry
