#include <gtest/gtest.h>

#include <string>

#include "tsd/core/error.hpp"
#include "tsd/geometry/generators.hpp"
#include "tsd/geometry/map_io.hpp"

using namespace tsd;
using namespace tsd::geometry;

namespace {

/// The message of the Error that parsing `wkt` throws, checking its kind.
std::string parse_error(const std::string& wkt) {
  try {
    parse_map_wkt(wkt, "test.wkt");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kInvalidData) << e.what();
    EXPECT_EQ(e.subject(), "test.wkt");
    return e.what();
  }
  ADD_FAILURE() << "accepted: " << wkt;
  return "";
}

}  // namespace

TEST(MapIo, ReadsEveryShippedMapWithStartAndGoal) {
  for (const char* name :
       {"corridor", "simple_polygon", "complex_polygon", "maze", "sle6", "sle8", "sle12"}) {
    const Map m = read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    ASSERT_EQ(m.parts.size(), 1u) << name;
    EXPECT_TRUE(m.start.has_value()) << name;
    EXPECT_TRUE(m.goal.has_value()) << name;
    EXPECT_GT(signed_area(m.parts[0].outer), 0) << name;
  }
}

TEST(MapIo, NormalisesRingOrientation) {
  // Clockwise shell, counter-clockwise hole: both flipped, not refused.
  const Map m =
      parse_map_wkt("POLYGON((0 0, 0 10, 10 10, 10 0, 0 0), (4 4, 6 4, 6 6, 4 6, 4 4))", "t");
  EXPECT_GT(signed_area(m.parts[0].outer), 0);
  ASSERT_EQ(m.parts[0].holes.size(), 1u);
  EXPECT_LT(signed_area(m.parts[0].holes[0]), 0);
  EXPECT_EQ(m.parts[0].outer.size(), 4u);  // closing vertex dropped
}

TEST(MapIo, DropsRepeatedVertices) {
  const Map m = parse_map_wkt("POLYGON((0 0, 10 0, 10 0, 10 10, 0 10, 0 0))", "t");
  EXPECT_EQ(m.parts[0].outer.size(), 4u);
}

TEST(MapIo, ReadsMultipolygonAndCollection) {
  const Map mp = parse_map_wkt(
      "MULTIPOLYGON(((0 0, 4 0, 4 4, 0 4, 0 0)), ((10 0, 14 0, 14 4, 10 4, 10 0)))", "t");
  EXPECT_EQ(mp.parts.size(), 2u);
  EXPECT_FALSE(mp.start.has_value());
  const Map gc = parse_map_wkt(
      "GEOMETRYCOLLECTION(POLYGON((0 0, 4 0, 4 4, 0 4, 0 0)), POINT(1 1), POINT(3 2))", "t");
  ASSERT_TRUE(gc.start && gc.goal);
  EXPECT_EQ(*gc.start, (Vec2{1, 1}));
  EXPECT_EQ(*gc.goal, (Vec2{3, 2}));
}

TEST(MapIo, WktRoundTripIsExact) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Map m = make_random_corridor(seed, 6, 3.0);
    const Map back = parse_map_wkt(to_wkt(m), "roundtrip");
    ASSERT_EQ(back.parts.size(), m.parts.size());
    EXPECT_EQ(back.parts[0].outer, m.parts[0].outer) << "seed " << seed;
    EXPECT_EQ(back.parts[0].holes, m.parts[0].holes) << "seed " << seed;
    EXPECT_EQ(*back.start, *m.start);
    EXPECT_EQ(*back.goal, *m.goal);
  }
}

TEST(MapIo, RefusesBadInputWithTheReason) {
  EXPECT_NE(parse_error("").find("empty"), std::string::npos);
  EXPECT_NE(parse_error("  \n ").find("empty"), std::string::npos);
  EXPECT_FALSE(parse_error("hello world").empty());
  EXPECT_FALSE(parse_error("POLYGON((0 0, 10 0, 10").empty());
  EXPECT_NE(parse_error("POLYGON((0 0, 10 0, 10 10, 0 10))").find("closed"), std::string::npos);
  const std::string bow = parse_error("POLYGON((0 0, 10 10, 10 0, 0 10, 0 0))");
  EXPECT_NE(bow.find("Self-intersection at (5 5)"), std::string::npos) << bow;
  EXPECT_NE(parse_error("POLYGON((0 0, nan 0, 10 10, 0 10, 0 0))").find("non-finite"),
            std::string::npos);
  EXPECT_NE(parse_error("POLYGON((0 0, inf 0, 10 10, 0 10, 0 0))").find("non-finite"),
            std::string::npos);
  EXPECT_NE(parse_error("LINESTRING(0 0, 1 1)").find("not a polygon"), std::string::npos);
  EXPECT_NE(parse_error("POINT(1 1)").find("not a polygon"), std::string::npos);
  EXPECT_NE(parse_error("POLYGON EMPTY").find("empty"), std::string::npos);
  EXPECT_NE(parse_error("GEOMETRYCOLLECTION(POLYGON((0 0, 4 0, 4 4, 0 4, 0 0)), POINT(1 1))")
                .find("POINT"),
            std::string::npos);
}

TEST(MapIo, MissingFileIsNoInput) {
  try {
    read_map_file("/nonexistent/map.wkt");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::kNoInput);
  }
}

TEST(MapIo, AnEmptyHoleIsNoObstacle) {
  // GEOS's validity suite (TestValid.xml): valid, and once a SIGFPE in tsdplan.
  const Map m = parse_map_wkt("POLYGON ((60 280, 260 180, 60 80, 60 280), EMPTY)", "t");
  ASSERT_EQ(m.parts.size(), 1u);
  EXPECT_EQ(m.parts[0].holes.size(), 0u);
  EXPECT_EQ(m.parts[0].outer.size(), 3u);
}
