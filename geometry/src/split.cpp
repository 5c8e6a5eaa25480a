#include "tsd/geometry/split.hpp"

#include <cassert>
#include <cmath>

#include "exact_split.hpp"
#include "tsd/core/error.hpp"

namespace tsd::geometry {
namespace detail {

std::vector<Epeck::Point_2> split_segment_exact(Vec2 a, Vec2 b, double lmax_m, SplitRule rule) {
  assert(lmax_m > 0 && std::isfinite(lmax_m));
  std::vector<Epeck::Point_2> out;
  const double d = distance(a, b);
  // Cut at a length a hair under L_max so rounding d can never make a leg longer than L_max;
  // the legs are then checked exactly below.
  const double cut = lmax_m * (1.0 - 1e-12);
  if (d <= lmax_m) return out;
  const auto pieces = static_cast<std::size_t>(std::ceil(d / cut));
  const Epeck::Point_2 pa = to_epeck(a);
  const Epeck::Vector_2 ab = to_epeck(b) - pa;
  for (std::size_t k = 1; k < pieces; ++k) {
    // Algorithm 3, line 5: p_via at L_max^w from the current start (paper), or k/n of the way.
    const double t = rule == SplitRule::kPaper
                         ? static_cast<double>(k) * cut / d
                         : static_cast<double>(k) / static_cast<double>(pieces);
    out.push_back(pa + Epeck::FT(t) * ab);
  }
  const Epeck::FT lmax2 = Epeck::FT(lmax_m) * Epeck::FT(lmax_m);
  Epeck::Point_2 prev = pa;
  for (std::size_t k = 0; k <= out.size(); ++k) {
    const Epeck::Point_2 next = k < out.size() ? out[k] : to_epeck(b);
    if (CGAL::squared_distance(prev, next) > lmax2) {
      throw Error(ErrorKind::kInternal, "", "split_segment: a leg exceeds L_max after splitting");
    }
    prev = next;
  }
  return out;
}

}  // namespace detail

std::vector<Vec2> split_segment(Vec2 a, Vec2 b, double lmax_m, SplitRule rule) {
  std::vector<Vec2> out;
  for (const auto& p : detail::split_segment_exact(a, b, lmax_m, rule)) {
    out.push_back(detail::to_vec2(p));
  }
  return out;
}

}  // namespace tsd::geometry
