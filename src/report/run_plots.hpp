// The plots of one run, drawn as the thesis draws them and readable on their own (title, axes
// with units, legend): per robot the estimated and GPS trajectories in arena coordinates (from
// the arena's lower-left corner, 0-5 m on the thesis maps), the accumulated error against the
// node number, the obstacle points, and the workspace matrix.
#pragma once

#include <string>
#include <vector>

#include "eval/recorder.hpp"
#include "eval/run_metrics.hpp"
#include "mapping/workspace_matrix.hpp"
#include "world/world.hpp"

namespace swarmmap::report {

/// Estimated (dead reckoning) and GPS trajectory of one robot over the faint world, in arena
/// coordinates (m from `corner`).
void plot_trajectory(const world::World& world, Vec2 corner,
                     const std::vector<eval::TrajectorySample>& samples, int robot,
                     const std::string& robot_name, const std::string& path);

/// Thesis accumulated error (%) and position error (m) at each node.
void plot_node_errors(const eval::RobotMetrics& robot, const std::string& path);

/// Obstacle points (world frame, m) over the faint true world, in arena coordinates.
void plot_obstacle_points(const world::World& world, Vec2 corner, const std::vector<Vec2>& points,
                          const std::string& robot_name, const std::string& path);

/// The thesis workspace matrix: obstacle cells black, axes in cells (x = column, y = row from
/// the south), as the thesis's figures.
void plot_workspace(const mapping::WorkspaceMatrix& ws, const std::string& title,
                    const std::string& path);

/// Draws the world's obstacles faintly, shifted by -corner (helper shared by the plots).
class Figure;
struct AxesSpec;
/// Axes spanning the world in arena coordinates (m from `corner`), labelled.
AxesSpec arena_axes(const world::World& world, Vec2 corner);
void draw_world_faint(Figure& fig, const world::World& world, Vec2 corner);

}  // namespace swarmmap::report
