#include "runner/map_coverage.hpp"

#include <cmath>
#include <cstdlib>

#include "mapping/grid_merge.hpp"
#include "mapping/occupancy_grid_map.hpp"

namespace swarmmap::runner {

namespace {
const mapping::OccupancyGridMap* grid_of(const agent::Agent& a) {
  return dynamic_cast<const mapping::OccupancyGridMap*>(&a.map());
}
}  // namespace

MapCoverage::MapCoverage(const RunAssembly& run, double period_s) : period_s_(period_s) {
  for (int i = 0; i < run.robots(); ++i) {
    const mapping::OccupancyGridMap* g = grid_of(*run.agents[i]);
    if (!g) continue;
    Robot r;
    r.index = i;
    // The truth on the grid's own lattice: its cells are anchored at the robot's frame origin,
    // which lies at the start offset in the world (the map_to_world of score()).
    r.truth = eval::make_map_truth(run.world(), g->cell_m(), {run.sim.true_pose(i).position},
                                   run.offsets[i]);
    r.coverage = eval::CoverageTracker(run.names[i]);
    robots_.push_back(std::move(r));
  }
  if (robots_.size() >= 2) {
    std::vector<Vec2> starts;
    for (const Robot& r : robots_) starts.push_back(run.sim.true_pose(r.index).position);
    team_.emplace();
    team_->truth =
        eval::make_map_truth(run.world(), grid_of(*run.agents[robots_[0].index])->cell_m(), starts);
    // The owner lattice covers the world's bounds (robots' grids know nothing beyond the walls
    // they see, a few cells outside at most: a margin of 8 cells).
    const double c = grid_of(*run.agents[robots_[0].index])->cell_m();
    const auto b = run.world().bounds();
    team_->cell_m = c;
    team_->owner_x0 = static_cast<int>(std::floor(b.min.x / c)) - 8;
    team_->owner_y0 = static_cast<int>(std::floor(b.min.y / c)) - 8;
    const int w = static_cast<int>(std::floor(b.max.x / c)) + 9 - team_->owner_x0;
    const int h = static_cast<int>(std::floor(b.max.y / c)) + 9 - team_->owner_y0;
    team_->owner = Grid<std::int8_t>(w, h, -1);
  }
}

void MapCoverage::score(double t_s, const RunAssembly& run) {
  if (t_s <= last_s_) return;
  last_s_ = t_s;
  for (Robot& r : robots_) {
    const mapping::OccupancyGridMap* g = grid_of(*run.agents[r.index]);
    const Pose2 map_to_world(run.offsets[r.index].x, run.offsets[r.index].y, 0.0);
    r.last = eval::score_map(r.truth, g->known_snapshot(1), map_to_world);
    r.coverage.record(t_s, r.last);
  }
  if (team_) {
    std::vector<mapping::GridInFrame> grids;
    for (const Robot& r : robots_) {
      const mapping::OccupancyGridMap* g = grid_of(*run.agents[r.index]);
      grids.push_back(
          {&g->grid(), g->known_box(), Pose2(run.offsets[r.index].x, run.offsets[r.index].y, 0.0)});
    }
    team_->map = mapping::merge_grids(grids);
    assign_owners(run);
    team_->last = eval::score_map(team_->truth, team_->map, Pose2());
    team_->coverage.record(t_s, team_->last);
  }
}

void MapCoverage::assign_owners(const RunAssembly& run) {
  const mapping::CellStateGrid& m = team_->map;
  const double c = team_->cell_m;
  for (int y = 0; y < m.geometry.height; ++y)
    for (int x = 0; x < m.geometry.width; ++x) {
      if (m.cells(x, y) == mapping::CellState::Unknown) continue;
      const Vec2 p = m.geometry.center(x, y);
      const int ox = static_cast<int>(std::floor(p.x / c)) - team_->owner_x0;
      const int oy = static_cast<int>(std::floor(p.y / c)) - team_->owner_y0;
      if (!team_->owner.in_bounds(ox, oy) || team_->owner(ox, oy) >= 0) continue;
      int best = -1, best_l = 0;
      for (const Robot& r : robots_) {
        const mapping::OccupancyGrid& g = grid_of(*run.agents[r.index])->grid();
        const Vec2 q = p - run.offsets[r.index];
        const int l = std::abs(static_cast<int>(g.log_odds(g.cell_index(q.x), g.cell_index(q.y))));
        if (l > best_l) {
          best_l = l;
          best = r.index;
        }
      }
      if (best >= 0) team_->owner(ox, oy) = static_cast<std::int8_t>(best);
    }
}

Grid<std::int8_t> MapCoverage::owners_of_last_map() const {
  if (!team_) return {};
  const mapping::CellStateGrid& m = team_->map;
  Grid<std::int8_t> out(m.geometry.width, m.geometry.height, -1);
  const double c = team_->cell_m;
  for (int y = 0; y < m.geometry.height; ++y)
    for (int x = 0; x < m.geometry.width; ++x) {
      const Vec2 p = m.geometry.center(x, y);
      const int ox = static_cast<int>(std::floor(p.x / c)) - team_->owner_x0;
      const int oy = static_cast<int>(std::floor(p.y / c)) - team_->owner_y0;
      if (team_->owner.in_bounds(ox, oy)) out(x, y) = team_->owner(ox, oy);
    }
  return out;
}

void MapCoverage::sample(double t_s, const RunAssembly& run) {
  if (robots_.empty() || t_s < next_s_) return;
  next_s_ = t_s + period_s_;
  score(t_s, run);
}

void MapCoverage::finish(double t_s, const RunAssembly& run) {
  score(t_s, run);
  if (!team_) return;
  // Each robot's own grid (not its team view: the fused cells it received are not its own
  // exploring), placed by its start offset as score() places it.
  std::vector<mapping::CellStateGrid> own;
  own.reserve(robots_.size());
  for (const Robot& r : robots_) own.push_back(grid_of(*run.agents[r.index])->known_snapshot(1));
  std::vector<eval::PlacedMap> placed;
  for (std::size_t k = 0; k < robots_.size(); ++k)
    placed.push_back(
        {&own[k], Pose2(run.offsets[robots_[k].index].x, run.offsets[robots_[k].index].y, 0.0)});
  team_->overlap = eval::map_overlap(team_->truth, placed);
}

std::string MapCoverage::csv() const {
  std::string s = std::string(eval::CoverageTracker::csv_header()) + "\n";
  for (const Robot& r : robots_) s += r.coverage.csv_rows();
  if (team_) s += team_->coverage.csv_rows();
  return s;
}

}  // namespace swarmmap::runner
