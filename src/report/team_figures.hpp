// Figures of a team run (issue 12, `make run` report): the merged map with each robot's area
// coloured, the team's topology over time, and the merged map's coverage curve. The data come
// from the evaluator (runner/map_coverage.hpp: the merged map in the world frame and, per cell,
// the robot that explored it first) and from events.jsonl (the DSCT protocol's and the injected
// failures' events); each figure's data are also returned so that the run can write them and
// tests can check them against the files.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid.hpp"
#include "eval/recorder.hpp"
#include "mapping/map_geometry.hpp"
#include "report/figure.hpp"

namespace swarmmap::report {

/// The merged map (world frame) and, per cell, the robot (index into `robots`) that explored it
/// first: the one whose own grid held the most evidence (largest |log-odds|) at the first
/// evaluator sample where any grid knew the cell; -1 where nobody did.
struct TeamAreaMap {
  mapping::CellStateGrid map;
  Grid<std::int8_t> owner;  ///< map.geometry.width x height
  std::vector<std::string> robots;
};

/// Cells of the merged map known (Free or Occupied) per owner; they sum to `explored`, the known
/// cells of the merged map (a known cell with no owner counts in `unowned`, never expected).
struct TeamAreaCounts {
  std::vector<std::int64_t> cells;  ///< per robot
  std::int64_t explored = 0;
  std::int64_t unowned = 0;
};
TeamAreaCounts count_areas(const TeamAreaMap& areas);

/// plots/team_areas.png: every known cell of the merged map filled with its owner's colour
/// (colors::categorical(robot); Free light, Occupied dark), unknown cells white, a legend with
/// each robot's cell count. Returns the world-to-pixel mapping. Error when there are no cells.
PixelMapping plot_team_areas(const TeamAreaMap& areas, const std::string& title,
                             const std::string& path);

/// One robot's role over [from_s, to_s): "searching", "member" (of `master`), "master" or
/// "dead" (a failure injected).
struct TopologySpan {
  int robot = 0;
  std::string role;
  int master = -1;  ///< the robot followed (member), itself (master), -1 otherwise
  double from_s = 0.0, to_s = 0.0;
};
struct TeamTopology {
  std::vector<std::string> robots;
  std::vector<TopologySpan> spans;  ///< by robot, then time; each robot's cover [0, end_s)
  double end_s = 0.0;
};

/// The roles over time from the recorded events: team_became_master (master), team_joined and
/// team_master_changed (member of the event's `other`), team_master_lost and
/// team_stepped_down (searching), failure_robot_dies / failure_master_killed (dead),
/// failure_robot_back (searching). Every robot starts searching at 0.
TeamTopology team_topology(const std::vector<std::string>& robots,
                           const std::vector<eval::RecordedEvent>& events, double end_s);
/// team_topology.csv: robot,role,master,from_s,to_s.
std::string topology_csv(const TeamTopology& topology);

/// plots/team_topology.png: one row per robot over time; a master's span is a tall bar in its
/// own colour, a member's a thinner bar in its master's colour with a vertical link drawn to
/// the master's row where it joins, searching a thin grey line, dead a black bar. The x axis is
/// time (s), y the robots. Returns the data-to-pixel mapping (y = robot index).
PixelMapping plot_team_topology(const TeamTopology& topology, const std::string& title,
                                const std::string& path);

}  // namespace swarmmap::report
