#pragma once
// Seeded map generators for tests, benchmarks and experiments: mazes, corridors along a
// polyline (spirals, zigzags, random walks) and rooms with pillars. Same arguments, same map.

#include <cstdint>
#include <vector>

#include "tsd/geometry/map.hpp"

namespace tsd::geometry {

/// A perfect maze on a grid (a random spanning tree of the cells, depth-first).
struct MazeSpec {
  int rows = 10;           ///< cells (≥ 1)
  int cols = 10;           ///< cells (≥ 1)
  double cell_m = 4.0;     ///< m, grid pitch
  double wall_m = 1.0;     ///< m, wall thickness; corridors are cell_m − wall_m wide
  std::uint64_t seed = 1;  ///< the spanning tree's random choices
};

/// The maze's free space, start at the centre of cell (0, 0), goal at cell (rows−1, cols−1).
Map make_maze(const MazeSpec& spec);

/// A corridor of `width_m` along `centreline` (mitred bends), start and goal at its ends.
/// Precondition: at least two distinct points.
Map make_corridor(const std::vector<Vec2>& centreline, double width_m);

/// A square spiral corridor with `turns` quarter-turns, legs growing by `pitch_m`.
Map make_spiral(int turns, double pitch_m, double width_m);

/// A zigzag corridor: `legs` legs of `leg_m`, alternating by `bend_deg` (sharp when large).
Map make_zigzag(int legs, double leg_m, double bend_deg, double width_m);

/// A `w_m` × `h_m` room with a grid of square pillars (holes) of side `pillar_m`, spaced
/// `spacing_m`; start and goal in opposite corners.
Map make_pillared_room(double w_m, double h_m, double pillar_m, double spacing_m);

/// A random corridor: a seeded random walk of `legs` legs (3–7 m, turns up to ±`max_turn_deg`),
/// `width_m` wide; start and goal at its ends. May have holes where the walk crosses itself.
Map make_random_corridor(std::uint64_t seed, int legs, double width_m, double max_turn_deg = 110);

/// A random corridor whose every turn is a right angle, left or right (never three in a row the
/// same way), `legs` legs of 3–7 m, `width_m` wide; start and goal at its ends. May cross itself
/// (a hole) where the walk comes back across an earlier leg.
Map make_random_right_angled_corridor(std::uint64_t seed, int legs, double width_m);

/// `rooms` (≥ 2) random rooms in a row, 4–8 m by 4–8 m each, their floors level, joined by
/// doors 1.0–1.3 m wide in walls 0.2 m thick, each door at random along its wall (at least
/// 0.5 m from the corners); start and goal at random in the first and last room, at least 1.5 m
/// from their walls.
Map make_random_rooms(std::uint64_t seed, int rooms);

}  // namespace tsd::geometry
