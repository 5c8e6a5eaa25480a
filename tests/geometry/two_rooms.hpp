#pragma once
// Test maps shared by the geometry suites.

#include "tsd/geometry/map.hpp"

namespace tsd::geometry::test {

// Two 6 m rooms with a 1 m wall between them: kRooms leaves a 3.6 m opening, kDoor a 1.2 m door.
inline const PolygonData kRooms{
    {{0, 0}, {13, 0}, {13, 6}, {7, 6}, {7, 3.6}, {6, 3.6}, {6, 6}, {0, 6}}, {}};
inline const PolygonData kDoor{{{0, 0},
                                {6, 0},
                                {6, 2.4},
                                {7, 2.4},
                                {7, 0},
                                {13, 0},
                                {13, 6},
                                {7, 6},
                                {7, 3.6},
                                {6, 3.6},
                                {6, 6},
                                {0, 6}},
                               {}};

}  // namespace tsd::geometry::test
