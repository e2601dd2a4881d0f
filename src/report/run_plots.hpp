// The plots of one run, drawn as the thesis draws them and readable on their own (title, axes
// with units, legend): per robot the estimated and GPS trajectories, the accumulated error
// against the node number, the obstacle points, and the workspace matrix. Maps are in the world
// frame (m), as `swarmmap world` and `plan` draw them (issue 14 item 20).
#pragma once

#include <string>
#include <vector>

#include "eval/recorder.hpp"
#include "eval/run_metrics.hpp"
#include "mapping/workspace_matrix.hpp"
#include "world/world.hpp"

namespace swarmmap::report {

class Figure;
struct AxesSpec;

/// Estimated (dead reckoning) and GPS trajectory of one robot over the faint world, in the world
/// frame (m), drawn into fig (which sets its axes).
void draw_trajectory(Figure& fig, const world::World& world,
                     const std::vector<eval::TrajectorySample>& samples, int robot,
                     const std::string& robot_name);
/// draw_trajectory into a PNG written atomically at path.
void plot_trajectory(const world::World& world, const std::vector<eval::TrajectorySample>& samples,
                     int robot, const std::string& robot_name, const std::string& path);

/// Thesis accumulated error (%) and position error (m) at each node.
void plot_node_errors(const eval::RobotMetrics& robot, const std::string& path);

/// Obstacle points (world frame, m) over the faint true world.
void plot_obstacle_points(const world::World& world, const std::vector<Vec2>& points,
                          const std::string& robot_name, const std::string& path);

/// The thesis workspace matrix: obstacle cells black, axes in cells (x = column, y = row from
/// the south), as the thesis's figures.
void plot_workspace(const mapping::WorkspaceMatrix& ws, const std::string& title,
                    const std::string& path);

/// Axes spanning the world's bounds plus 5 cm, in the world frame (m), labelled "x (m)", "y (m)".
AxesSpec world_axes(const world::World& world);
/// Draws the world's obstacles faintly (helper shared by the plots).
void draw_world_faint(Figure& fig, const world::World& world);

}  // namespace swarmmap::report
