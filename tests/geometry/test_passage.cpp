#include <gtest/gtest.h>

#include "tsd/geometry/map_io.hpp"
#include "tsd/geometry/passage.hpp"
#include "tsd/geometry/units_check.hpp"
#include "two_rooms.hpp"

using namespace tsd;
using namespace tsd::geometry;
using tsd::geometry::test::kDoor;
using tsd::geometry::test::kRooms;

namespace {

PolygonData scaled(PolygonData p, double s) {
  for (Vec2& v : p.outer) v = s * v;
  for (Ring& h : p.holes) {
    for (Vec2& v : h) v = s * v;
  }
  return p;
}
}  // namespace

TEST(Passage, DoorAndOpeningWidths) {
  const auto door = narrowest_passage_m(kDoor, 0.1, 13);
  ASSERT_TRUE(door.has_value());
  EXPECT_NEAR(*door, 1.2, 0.03);
  const auto opening = narrowest_passage_m(kRooms, 0.1, 13);
  ASSERT_TRUE(opening.has_value());
  EXPECT_NEAR(*opening, 3.6, 0.08);
  // Searched only up to 1 m, the door is not found.
  EXPECT_FALSE(narrowest_passage_m(kDoor, 0.1, 1.0).has_value());
}

TEST(Passage, AnObstacleNearAWallMakesAPassage) {
  // A 10 m room with a 2 m pillar 1.5 m from its south wall and 6.5 m from the others.
  const PolygonData room{{{0, 0}, {10, 0}, {10, 10}, {0, 10}},
                         {{{1.5, 1.5}, {1.5, 3.5}, {3.5, 3.5}, {3.5, 1.5}}}};
  const auto w = narrowest_passage_m(room, 0.1, 10);
  ASSERT_TRUE(w.has_value());
  EXPECT_NEAR(*w, 1.5, 0.03);
}

TEST(Passage, RoomsWithoutObstaclesHaveNone) {
  EXPECT_FALSE(narrowest_passage_m(PolygonData{{{0, 0}, {12, 0}, {12, 12}, {0, 12}}, {}}, 0.1, 12)
                   .has_value());
  // An L: both arms shrink to nothing together, no passage closes.
  EXPECT_FALSE(narrowest_passage_m(
                   PolygonData{{{0, 0}, {10, 0}, {10, 2}, {2, 2}, {2, 10}, {0, 10}}, {}}, 0.1, 10)
                   .has_value());
}

TEST(Passage, UnitsWarnings) {
  EXPECT_FALSE(units_warning(Map{{kDoor}, {}, {}}).has_value());
  // The same rooms in decimetres: a 36 m opening.
  const auto dm = units_warning(Map{{scaled(kRooms, 10)}, {}, {}});
  ASSERT_TRUE(dm.has_value());
  EXPECT_NE(dm->find("narrowest passage is 36."), std::string::npos) << *dm;
  EXPECT_NE(dm->find("decimetres"), std::string::npos) << *dm;
  // In millimetres: 13 km.
  const auto mm = units_warning(Map{{scaled(kDoor, 1000)}, {}, {}});
  ASSERT_TRUE(mm.has_value());
  EXPECT_NE(mm->find("spans 13.0 km"), std::string::npos) << *mm;
  // Two parts: the narrower passage of either counts.
  EXPECT_FALSE(units_warning(Map{{scaled(kRooms, 10), scaled(kDoor, 5)}, {}, {}}).has_value());
}

TEST(Passage, TheShippedMapsGetNoUnitsWarning) {
  for (const char* name : {"corridor", "simple_polygon", "complex_polygon", "maze", "maze_grid",
                           "sle6", "sle8", "sle12", "doors", "l_corridor"}) {
    const Map map = read_map_file(std::string(TSD_MAPS_DIR) + "/" + name + ".wkt");
    const auto w = units_warning(map);
    EXPECT_FALSE(w.has_value()) << name << ": " << *w;
  }
  const Map warehouse = read_map_file(std::string(TSD_MAPS_DIR) + "/warehouse.yaml");
  const auto w = units_warning(warehouse);
  EXPECT_FALSE(w.has_value()) << *w;
}
