#include <gtest/gtest.h>

#include <random>

#include "exact_split.hpp"
#include "tsd/geometry/split.hpp"

using namespace tsd;
using namespace tsd::geometry;

// Hand-worked Algorithm 3: 10 m at L_max 4 → p_via at 4 m, then at 8 m, rest 2 m.
TEST(Split, PaperRuleTenMetresAtFour) {
  const auto pts = split_segment({0, 0}, {10, 0}, 4.0, SplitRule::kPaper);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].x, 4.0, 1e-9);
  EXPECT_NEAR(pts[1].x, 8.0, 1e-9);
  EXPECT_EQ(pts[0].y, 0.0);
}

TEST(Split, EvenRuleTenMetresAtFour) {
  const auto pts = split_segment({0, 0}, {10, 0}, 4.0, SplitRule::kEven);
  ASSERT_EQ(pts.size(), 2u);
  EXPECT_NEAR(pts[0].x, 10.0 / 3, 1e-9);
  EXPECT_NEAR(pts[1].x, 20.0 / 3, 1e-9);
}

TEST(Split, ShortLegIsNotSplit) {
  EXPECT_TRUE(split_segment({0, 0}, {3, 4}, 5.0, SplitRule::kPaper).empty());
  EXPECT_TRUE(split_segment({1, 1}, {1, 1}, 1.0, SplitRule::kEven).empty());
}

// Exact arithmetic: every split point lies on its segment, in order, and every leg ≤ L_max.
TEST(Split, ExactPointsLieOnTheSegmentAndLegsKeepLmax) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> coord(-50, 50);
  std::uniform_real_distribution<double> len(0.3, 7);
  for (int trial = 0; trial < 300; ++trial) {
    const Vec2 a{coord(rng), coord(rng)};
    const Vec2 b{coord(rng), coord(rng)};
    const double lmax = len(rng);
    for (SplitRule rule : {SplitRule::kPaper, SplitRule::kEven}) {
      const auto pts = detail::split_segment_exact(a, b, lmax, rule);
      const detail::Epeck::Point_2 ea = detail::to_epeck(a);
      const detail::Epeck::Point_2 eb = detail::to_epeck(b);
      const detail::Epeck::FT l2 = detail::Epeck::FT(lmax) * detail::Epeck::FT(lmax);
      detail::Epeck::Point_2 prev = ea;
      for (const auto& p : pts) {
        EXPECT_TRUE(CGAL::collinear(ea, eb, p));
        EXPECT_TRUE(CGAL::collinear_are_strictly_ordered_along_line(prev, p, eb));
        EXPECT_LE(CGAL::squared_distance(prev, p), l2);
        prev = p;
      }
      EXPECT_LE(CGAL::squared_distance(prev, eb), l2);
      EXPECT_EQ(pts.size() + 1,
                static_cast<std::size_t>(std::ceil(distance(a, b) / (lmax * (1 - 1e-12)))));
    }
  }
}
