// Seeded map classes for planner benchmarks, modelled on two of the Moving AI sets (Sturtevant,
// "Benchmarks for Grid-Based Pathfinding", 2012) without copying any of their maps:
// - room maps ("room" set, e.g. 64room_000): square rooms of `room` cells on a side (walls one
//   cell thick on every multiple of `room`), each wall between two neighbouring rooms opened by
//   one door of random position and width; a random spanning tree of the rooms always gets its
//   doors, every other wall with probability door_probability, so all rooms are connected;
// - open maps (arena-like, "dao" set): one large open area with sparse rectangular blocks and
//   single pillars, the obstacles covering about `coverage` of the cells.
// Queries: pairs of free cells in one component (8-connected without corner cutting), with the
// optimal length from a full cost field, so a benchmark can check every result like a .scen.
// Everything comes from core::Rng streams of the seed, so a seed names a map on every platform.
#pragma once

#include <cstdint>
#include <vector>

#include "core/grid.hpp"
#include "planning/plan_types.hpp"

namespace swarmmap::planning {

struct RoomMapParams {
  int width = 512;
  int height = 512;
  int room = 64;                  ///< room pitch (cells): rooms have room - 1 free cells a side
  int max_door = 8;               ///< door widths are drawn uniformly in 1 .. max_door cells
  double door_probability = 0.5;  ///< for a wall not on the spanning tree
};

struct OpenMapParams {
  int width = 512;
  int height = 512;
  double coverage = 0.06;  ///< target fraction of blocked cells (rectangles, then pillars)
  int min_block = 3;       ///< block sides drawn uniformly in min_block .. max_block cells
  int max_block = 24;
  double pillar_share = 0.1;  ///< share of the coverage given to single-cell pillars
};

/// 1 = obstacle. Error when a size is below 3 cells, room < 4, max_door < 1 or > room - 3,
/// or a probability outside [0, 1].
Grid<std::uint8_t> room_map(const RoomMapParams& params, std::uint64_t seed);
/// 1 = obstacle. Error when a size is below 3 cells, coverage outside [0, 0.5] or block sides
/// not 1 <= min_block <= max_block.
Grid<std::uint8_t> open_map(const OpenMapParams& params, std::uint64_t seed);

struct BenchQuery {
  Cell start, goal;
  double optimal_length;  ///< 8-connected, no corner cutting, 1 and sqrt 2 steps
};

/// `starts` start cells drawn uniformly among free cells, each with `goals_per_start` goals
/// drawn among the free cells it reaches (start != goal), the optimal length from a cost field
/// of the start. Ordered start by start. Error when the grid has no two connected free cells.
std::vector<BenchQuery> bench_queries(const Grid<std::uint8_t>& grid, int starts,
                                      int goals_per_start, std::uint64_t seed);

}  // namespace swarmmap::planning
