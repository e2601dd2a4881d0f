#include "runner/team_network.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "mapping/occupancy_grid_map.hpp"
#include "sim/static_geometry.hpp"

namespace swarmmap::runner {

namespace {
std::optional<team::FusionCentre> make_fusion(const Scenario& s, const RunAssembly& run) {
  if (!run.team) return std::nullopt;
  team::FusionCentreConfig fc;
  fc.expected_robots = run.robots();
  fc.merge_cell_m = s.team.merge_cell_m;
  fc.deadline_s = s.team.deadline_s;
  // The centre sends the mission goal with the merged map, as the thesis's supervisor sent the
  // checkpoint. With `goal: start` every robot goes back to its own start instead, so the
  // robots ignore the message's goal (AgentDeployment::use_team_goal).
  fc.goal = {run.goal.center, run.goal.radius_m};
  return team::FusionCentre(run.fusion_id, fc);
}
}  // namespace

TeamNetwork::TeamNetwork(const Scenario& s, const RunAssembly& run)
    : n_(run.robots()),
      team_(run.team),
      fusion_(make_fusion(s, run)),
      fusion_pos_(s.team.fusion_position.value_or(
          (run.world().bounds().min + run.world().bounds().max) * 0.5)),
      radio_(s.team.radio, Rng::stream(s.seed, "radio")),
      inboxes_(static_cast<std::size_t>(n_ + (team_ ? 1 : 0))),
      positions_(inboxes_.size()) {
  // Walls matter only when a link may not cross them or attenuates through them; otherwise the
  // medium never looks at them and the thesis's runs stay as they were.
  const sim::RadioConfig& r = s.team.radio;
  if (r.max_walls >= 0 || r.path_loss.enabled) radio_.set_walls(sim::StaticGeometry(run.world()));
  if (s.team.protocol != "dsct") return;
  team::TeamMappingConfig tc;
  tc.dsct = s.team.dsct;
  // Map merging (team.unknown_start_poses, team.mlif).
  unknown_start_poses_ = s.team.merge.unknown_start_poses;
  tc.unknown_start_poses = unknown_start_poses_;
  tc.align_retry_s = s.team.merge.align_retry_s;
  tc.alignment.min_omega = s.team.merge.align_min_omega;
  tc.alignment.min_overlap_cells = s.team.merge.align_min_overlap_cells;
  tc.align_confirmations = s.team.merge.align_confirmations;
  tc.share_period_s = s.team.merge.map_share_period_s;
  // A compass keeps each robot's frame on the world's axes (its first fix, the compass
  // heading): the relative rotation is the compass errors. Without one on every robot, any.
  bool compass = true;
  for (const ScenarioRobot& r : s.robots) compass = compass && r.loaded.description.compass.present;
  if (compass && s.team.merge.align_max_rotation_deg < 180.0)
    tc.alignment.max_rotation_rad = deg2rad(s.team.merge.align_max_rotation_deg);
  tc.mlif = s.team.mlif.enabled;
  tc.mlif_config.age_out_s = s.team.mlif.age_out_s;
  tc.mlif_config.body_radius_m = s.team.mlif.body_radius_m;
  tc.pose_period_s = s.team.dsct.heartbeat_period_s;
  for (int i = 0; i < n_; ++i) {
    const auto* g = dynamic_cast<const mapping::OccupancyGridMap*>(&run.agents[i]->map());
    if (!g)
      throw Error(s.path, 0,
                  fmt::format("team.protocol dsct: robot '{}' has no occupancy grid to share "
                              "(behaviour.mapping.kind: grid)",
                              run.names[i]));
    tc.grid = g->grid().config();
    tc.mlif_config.min_speck_cells =
        std::max(1, static_cast<int>(std::ceil(s.team.mlif.min_speck_m / tc.grid.cell_m - 1e-9)));
    transports_.push_back(std::make_unique<RadioTransport>(radio_, i, r.packet_bytes));
    // The known start poses: every robot's frame origin (its first GPS fix) in the world.
    teams_.push_back(
        std::make_unique<team::TeamMapping>(*transports_.back(), i, run.offsets, tc, 0.0));
    // The explorer plans on the robot's grid with the fused grid its team map layer holds.
    // With unknown start poses the fused grid is in the master's frame, which a member does
    // not know: each robot explores on its own grid (docs/team.md).
    if (!unknown_start_poses_)
      run.agents[i]->attach_team([tm = teams_.back().get()] { return tm->fused(); });
  }
  // Coordinated exploration: one coordinator per robot with a frontier explorer (all or none).
  offsets_ = run.offsets;
  bool frontier = s.team.coordination.enabled;
  for (int i = 0; i < n_ && frontier; ++i) frontier = run.agents[i]->frontier_explorer() != nullptr;
  if (frontier) {
    for (int i = 0; i < n_; ++i) {
      team::FrontierCoordinationConfig cc = s.team.coordination;
      cc.packet_bytes = r.packet_bytes;
      // The discount's reach is the sensor's (Burgard et al. 2005: P(visible) within range).
      const double range = run.agents[i]->frontier_explorer()->config().sensor_range_m;
      cc.allocation.sensor_range_m = range;
      cc.allocation.tour.iterations = 200;  // at most targets_per_robot + 1 nodes
      coord_.push_back(std::make_unique<team::FrontierCoordinator>(i, cc));
      discount_radius_.push_back(range);
    }
    coord_applied_.assign(static_cast<std::size_t>(n_), 0);
    applied_targets_.assign(static_cast<std::size_t>(n_), {});
    applied_on_.assign(static_cast<std::size_t>(n_), false);
  }
  failures_ = s.team.failures;
  timeout_s_ = s.team.dsct.timeout_s();
  dead_.assign(static_cast<std::size_t>(n_), false);
  radio_base_ = r;
  partition_side_.assign(static_cast<std::size_t>(n_), 1);
  for (const std::string& g : failures_.partition.group)
    if (const int k = robot_index(run.names, g); k >= 0) partition_side_[k] = 0;
}

void TeamNetwork::deliver(double t, const sim::Simulator& sim) {
  for (int i = 0; i < n_; ++i) positions_[i] = sim.true_pose(i).position;
  if (team_) positions_[n_] = fusion_pos_;
  for (auto& in : inboxes_) in.clear();
  radio_.deliver(t, positions_, inboxes_);
  for (std::size_t i = 0; i < transports_.size(); ++i) {
    if (dead(static_cast<int>(i))) {  // switched off: what reaches it is not heard
      inboxes_[i].clear();
      continue;
    }
    transports_[i]->accept(inboxes_[i]);
    transports_[i]->set_now(positions_[i], t);
  }
}

std::vector<team::CoordinationEvent> TeamNetwork::take_coordination_events(int robot) {
  if (coord_.empty()) return {};
  return coord_[robot]->take_events();
}

namespace {
// A robot's report: where it is and its explorer's reachable frontiers of the last choice
// (common frame): its current goal first (the allocation's hysteresis keeps it on it), then
// the best first by the explorer's own score without the team discount.
team::RobotFrontiers report_of(const agent::Agent& a, const explore::FrontierExplorer& fe,
                               Vec2 offset, std::size_t max_candidates, bool by_gain) {
  team::RobotFrontiers r;
  r.position_m = a.estimate().position + offset;
  const explore::FrontierExplorerConfig& c = fe.config();
  std::vector<std::pair<double, team::FrontierCandidate>> scored;
  for (const explore::Frontier& f : fe.frontiers()) {
    if (!f.has_goal || (f.status != explore::FrontierStatus::Candidate &&
                        f.status != explore::FrontierStatus::Chosen))
      continue;
    scored.push_back({c.gain_scale * f.gain - c.potential_scale * f.path_cost_m,
                      {f.goal_m + offset, f.gain, f.path_cost_m}});
  }
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& x, const auto& y) { return x.first > y.first; });
  if (const std::optional<Vec2> goal = fe.current_goal()) {
    auto cur = scored.end();
    double best = fe.config().blacklist_radius_m;
    for (auto it = scored.begin(); it != scored.end(); ++it)
      if (const double d = (it->second.position_m - offset - *goal).norm(); d <= best)
        best = d, cur = it;
    if (cur != scored.end()) std::rotate(scored.begin(), cur, cur + 1);
  }
  if (!by_gain) {
    for (std::size_t i = 0; i < scored.size() && i < max_candidates; ++i)
      r.candidates.push_back(scored[i].second);
    return r;
  }
  // value_first ranks by utility: after the current goal, the best by score and the largest by
  // gain in turn, so a large place far off (last by score) is reported too.
  std::vector<std::size_t> order(scored.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  const std::size_t head = fe.current_goal() && !scored.empty() ? 1 : 0;
  std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(head), order.end(),
                   [&](std::size_t x, std::size_t y) {
                     return scored[x].second.gain_m2 > scored[y].second.gain_m2;
                   });
  std::vector<bool> taken(scored.size(), false);
  std::size_t next_score = 0, next_gain = 0;
  for (std::size_t k = 0; r.candidates.size() < std::min(max_candidates, scored.size()); ++k) {
    std::size_t pick = 0;
    if (k % 2 == 0) {
      while (taken[next_score]) ++next_score;
      pick = next_score;
    } else {
      while (taken[order[next_gain]]) ++next_gain;
      pick = order[next_gain];
    }
    taken[pick] = true;
    r.candidates.push_back(scored[pick].second);
  }
  return r;
}
}  // namespace

std::vector<team::DsctEvent> TeamNetwork::step_team(int robot, double t, agent::Agent& agent) {
  if (teams_.empty()) return {};
  const auto& g = static_cast<const mapping::OccupancyGridMap&>(agent.map());
  team::TeamMapping& tm = *teams_[robot];
  tm.step(t, g.grid(), agent.estimate().position);
  if (!coord_.empty()) {
    team::FrontierCoordinator& fc = *coord_[robot];
    explore::FrontierExplorer& fe = *agent.frontier_explorer();
    const Vec2 off = offsets_[robot];
    fc.step(t, tm,
            fc.due(t) ? report_of(agent, fe, off, 255,
                                  fc.config().allocation.rule == team::AllocationRule::ValueFirst)
                      : team::RobotFrontiers{});
    if (fc.version() != coord_applied_[robot]) {
      // The explorer steers clear of the teammates' targets (robot frame); none: alone. A new
      // set forces a full frontier choice, so targets that moved less than the explorer's
      // blacklist radius (the same frontier, re-detected) are not handed over again.
      coord_applied_[robot] = fc.version();
      const bool follows = fc.config().allocation.rule == team::AllocationRule::ValueFirst &&
                           tm.node().members().size() > 1;
      std::vector<Vec2> others;
      for (const Vec2& p : fc.others_targets()) others.push_back(p - off);
      std::vector<Vec2>& was = applied_targets_[robot];
      bool same = others.size() == was.size() && fc.coordinated() == applied_on_[robot];
      for (std::size_t k = 0; same && k < others.size(); ++k)
        same = (others[k] - was[k]).norm() <= fe.config().blacklist_radius_m;
      if (!same) {
        was = others;
        applied_on_[robot] = fc.coordinated();
        // The master gave this robot its current goal (the hysteresis keeps it, even close to
        // a teammate's): no new choice. Otherwise it chooses again when a teammate's target
        // discounts the goal below release_utility (the master gave that place away).
        double release = fc.config().release_utility;
        if (const std::optional<Vec2> goal = fe.current_goal();
            follows ||
            (goal && !fc.own_targets().empty() &&
             (fc.own_targets().front() - off - *goal).norm() <= fe.config().blacklist_radius_m))
          release = 0.0;
        fe.set_team_targets(std::move(others), discount_radius_[robot], release);
      }
      // value_first: the robot drives to its first assigned target (with teammates only: a
      // robot alone keeps its own choice, as before).
      if (follows && fc.coordinated() && !fc.own_targets().empty())
        fe.set_assigned_target(fc.own_targets().front() - off);
      else
        fe.set_assigned_target(std::nullopt);
    }
  }
  std::vector<team::DsctEvent> events = tm.take_events();
  for (const team::DsctEvent& e : events)
    for (Death& d : deaths_) {
      if (robot == d.robot || t < d.at_s) continue;
      // Detected: the first drop of the dead robot, announced or noticed by anyone.
      if (d.detected_s < 0 && e.other == d.robot &&
          (e.kind == team::DsctEvent::Kind::MemberDropped ||
           e.kind == team::DsctEvent::Kind::MasterLost)) {
        d.detected_s = t;
        d.detected_by = robot;
      }
      // Elected: the first robot to become master after the master died. It fused in this
      // step already (with the inherited grid), so the cells kept are counted now.
      if (d.was_master && d.elected_s < 0 && e.kind == team::DsctEvent::Kind::BecameMaster) {
        d.elected_s = t;
        d.new_master = robot;
        d.inherited_known = tm.stats().inherited_known_cells;
        if (d.fused) {
          const mapping::OccupancyGrid* now = tm.fused();
          d.kept = 0;
          const mapping::CellBox& w = d.fused->window();
          for (int y = w.y0; y < w.y1; ++y)
            for (int x = w.x0; x < w.x1; ++x)
              if (d.fused->log_odds(x, y) != 0 && now && now->log_odds(x, y) != 0) ++d.kept;
        }
      }
    }
  return events;
}

void TeamNetwork::kill(int robot, double t, double back_at_s, const RunAssembly& run) {
  Death d;
  d.robot = robot;
  d.at_s = t;
  d.back_at_s = back_at_s;
  d.was_master = teams_[robot]->node().role() == team::Role::Master;
  if (const mapping::OccupancyGrid* f = teams_[robot]->fused(); f && d.was_master) {
    d.fused = *f;
    d.fused_known = f->known_cells();
  }
  // Its area: the cells (common frame) its own grid knows and no other robot's own grid does.
  const auto grid_of = [&](int i) -> const mapping::OccupancyGrid& {
    return static_cast<const mapping::OccupancyGridMap&>(run.agents[i]->map()).grid();
  };
  const mapping::OccupancyGrid& mine = grid_of(robot);
  const double c = mine.cell_m();
  const mapping::CellBox& w = mine.window();
  for (int y = w.y0; y < w.y1; ++y)
    for (int x = w.x0; x < w.x1; ++x) {
      if (mine.log_odds(x, y) == 0) continue;
      const Vec2 p = Vec2{(x + 0.5) * c, (y + 0.5) * c} + run.offsets[robot];
      bool other = false;
      for (int j = 0; j < n_ && !other; ++j) {
        if (j == robot) continue;
        const mapping::OccupancyGrid& g = grid_of(j);
        const Vec2 q = p - run.offsets[j];
        other = g.log_odds(g.cell_index(q.x), g.cell_index(q.y)) != 0;
      }
      if (!other) d.area.push_back(p);
    }
  dead_[robot] = true;
  deaths_.push_back(std::move(d));
}

std::vector<TeamNetwork::FailureEvent> TeamNetwork::apply_failures(double t,
                                                                   const RunAssembly& run) {
  std::vector<FailureEvent> out;
  if (teams_.empty() || !failures_.any()) return out;
  const RobotDeathConfig& rd = failures_.robot_dies;
  if (rd.at_s >= 0 && !robot_dies_done_ && t >= rd.at_s) {
    robot_dies_done_ = true;
    const int k = robot_index(run.names, rd.robot);
    kill(k, t, rd.back_at_s, run);
    out.push_back({k, "failure_robot_dies",
                   fmt::format("{} stops moving and talking ({})", rd.robot,
                               team::role_name(teams_[k]->node().role()))});
  }
  const MasterKillConfig& mk = failures_.master_killed;
  if (mk.at_s >= 0 && !master_kill_done_ && t >= mk.at_s) {
    master_kill_done_ = true;
    int k = -1;
    for (int i = 0; i < n_ && k < 0; ++i)
      if (!dead_[i] && teams_[i]->node().role() == team::Role::Master) k = i;
    if (k < 0) {
      out.push_back({-1, "failure_master_killed", "no master at this time: nobody killed"});
    } else {
      kill(k, t, mk.back_at_s, run);
      out.push_back({k, "failure_master_killed",
                     fmt::format("master {} stops moving and talking (term {})", run.names[k],
                                 teams_[k]->node().term())});
    }
  }
  for (Death& d : deaths_)
    if (d.back_at_s >= 0 && dead_[d.robot] && t >= d.back_at_s) {
      dead_[d.robot] = false;
      out.push_back(
          {d.robot, "failure_robot_back",
           fmt::format("{} comes back (dead since {:.3f} s)", run.names[d.robot], d.at_s)});
    }
  const RadioDegradedConfig& rg = failures_.radio_degraded;
  if (rg.from_s >= 0) {
    const bool in = t >= rg.from_s && t < rg.to_s;
    if (in && !degraded_) {
      degraded_ = true;
      const double range = rg.range_m >= 0 ? rg.range_m : radio_base_.range_m;
      const double loss =
          rg.loss_probability >= 0 ? rg.loss_probability : radio_base_.loss_probability;
      radio_.set_conditions(range, loss);
      out.push_back(
          {-1, "failure_radio_degraded",
           fmt::format("range {} m, loss probability {} until {} s", range, loss, rg.to_s)});
    } else if (!in && degraded_) {
      degraded_ = false;
      radio_.set_conditions(radio_base_.range_m, radio_base_.loss_probability);
      out.push_back({-1, "failure_radio_restored",
                     fmt::format("range {} m, loss probability {}", radio_base_.range_m,
                                 radio_base_.loss_probability)});
    }
  }
  const PartitionConfig& pc = failures_.partition;
  if (pc.from_s >= 0) {
    const bool in = t >= pc.from_s && t < pc.to_s;
    if (in && !partitioned_) {
      partitioned_ = true;
      radio_.set_partition(partition_side_);
      out.push_back({-1, "failure_partition",
                     fmt::format("[{}] out of range of the others until {} s",
                                 fmt::join(pc.group, ", "), pc.to_s)});
    } else if (!in && partitioned_) {
      partitioned_ = false;
      radio_.set_partition({});
      out.push_back({-1, "failure_partition_healed", "every robot in range again"});
    }
  }
  return out;
}

std::optional<nlohmann::json> TeamNetwork::failure_metrics(const RunAssembly& run) const {
  if (teams_.empty() || !failures_.any()) return std::nullopt;
  nlohmann::json j;
  j["heartbeat_timeout_s"] = timeout_s_;
  j["deaths"] = nlohmann::json::array();
  const auto opt = [](double v) { return v >= 0 ? nlohmann::json(v) : nlohmann::json(); };
  for (const Death& d : deaths_) {
    nlohmann::json e;
    e["robot"] = run.names[d.robot];
    e["at_s"] = d.at_s;
    e["back_at_s"] = opt(d.back_at_s);
    e["was_master"] = d.was_master;
    e["detected_s"] = opt(d.detected_s);
    e["time_to_detect_s"] = opt(d.detected_s >= 0 ? d.detected_s - d.at_s : -1);
    e["detected_by"] =
        d.detected_by >= 0 ? nlohmann::json(run.names[d.detected_by]) : nlohmann::json();
    if (d.was_master) {
      e["elected_s"] = opt(d.elected_s);
      const double te = d.elected_s >= 0 ? d.elected_s - d.at_s : -1;
      e["time_to_elect_s"] = opt(te);
      e["time_to_elect_timeouts"] = te >= 0 ? nlohmann::json(te / timeout_s_) : nlohmann::json();
      e["new_master"] =
          d.new_master >= 0 ? nlohmann::json(run.names[d.new_master]) : nlohmann::json();
      e["fused_known_cells"] = d.fused_known;
      e["fused_cells_kept"] = d.kept;
      e["fused_kept_fraction"] = d.fused_known > 0 && d.kept >= 0
                                     ? nlohmann::json(double(d.kept) / double(d.fused_known))
                                     : nlohmann::json();
      e["inherited_known_cells"] = d.inherited_known;
    }
    // Its area re-explored: of the cells only it knew when it died, those another robot's own
    // grid knows at the end (sensed again, not merely received with the fused grid).
    std::int64_t again = 0;
    for (const Vec2& p : d.area)
      for (int j2 = 0; j2 < n_; ++j2) {
        if (j2 == d.robot) continue;
        const mapping::OccupancyGrid& g =
            static_cast<const mapping::OccupancyGridMap&>(run.agents[j2]->map()).grid();
        const Vec2 q = p - run.offsets[j2];
        if (g.log_odds(g.cell_index(q.x), g.cell_index(q.y)) != 0) {
          ++again;
          break;
        }
      }
    e["area_cells"] = static_cast<std::int64_t>(d.area.size());
    e["area_reexplored_cells"] = again;
    e["area_reexplored_fraction"] =
        d.area.empty() ? nlohmann::json() : nlohmann::json(double(again) / double(d.area.size()));
    j["deaths"].push_back(std::move(e));
  }
  return j;
}

std::vector<team::MergeEvent> TeamNetwork::take_merge_events(int robot, const RunAssembly& run) {
  if (teams_.empty()) return {};
  std::vector<team::MergeEvent> out = teams_[robot]->take_merge_events();
  const auto grid_of = [&](int i) -> const mapping::OccupancyGrid& {
    return static_cast<const mapping::OccupancyGridMap&>(run.agents[i]->map()).grid();
  };
  for (const team::MergeEvent& e : out) {
    std::int64_t overlap = -1;
    if (const mapping::OccupancyGrid* g =
            e.inherited ? nullptr : teams_[robot]->receiver().replica(e.robot)) {
      overlap = 0;
      const double c = g->cell_m();
      const mapping::CellBox& w = g->window();
      for (int y = w.y0; y < w.y1; ++y)
        for (int x = w.x0; x < w.x1; ++x) {
          if (g->log_odds(x, y) == 0) continue;
          const Vec2 p = Vec2{(x + 0.5) * c, (y + 0.5) * c} + run.offsets[e.robot];
          for (int j = 0; j < n_; ++j) {
            if (j == e.robot) continue;
            const mapping::OccupancyGrid& o = grid_of(j);
            const Vec2 q = p - run.offsets[j];
            if (o.log_odds(o.cell_index(q.x), o.cell_index(q.y)) != 0) {
              ++overlap;
              break;
            }
          }
        }
    }
    merges_.push_back({robot, e, overlap});
  }
  return out;
}

std::optional<nlohmann::json> TeamNetwork::merge_metrics(const RunAssembly& run) const {
  if (teams_.empty()) return std::nullopt;
  nlohmann::json j;
  j["unknown_start_poses"] = unknown_start_poses_;
  team::TeamMappingStats sum;
  for (const auto& tm : teams_) {
    const team::TeamMappingStats& x = tm->stats();
    sum.alignments += x.alignments;
    sum.alignments_accepted += x.alignments_accepted;
    sum.mlif_aged_cells += x.mlif_aged_cells;
    sum.mlif_body_cells += x.mlif_body_cells;
    sum.mlif_speck_cells += x.mlif_speck_cells;
    sum.pose_reports_sent += x.pose_reports_sent;
  }
  j["alignments"] = sum.alignments;
  j["alignments_accepted"] = sum.alignments_accepted;
  j["mlif"] = {{"aged_cells", sum.mlif_aged_cells},
               {"body_cells", sum.mlif_body_cells},
               {"speck_cells", sum.mlif_speck_cells},
               {"pose_reports_sent", sum.pose_reports_sent}};
  // Each accepted alignment against the truth: robot frames are their first fixes with world
  // axes, so the true transform of robot b's frame in master a's is a pure translation.
  nlohmann::json acc = nlohmann::json::array(), rej = nlohmann::json::array();
  double worst_m = 0.0, worst_deg = 0.0;
  for (const Merge& m : merges_) {
    nlohmann::json a = {{"t_s", m.e.t_s},
                        {"master", run.names[m.master]},
                        {"robot", run.names[m.e.robot]},
                        {"inherited", m.e.inherited},
                        {"omega", m.e.omega},
                        {"overlap_cells", m.e.overlap_cells},
                        {"true_overlap_cells", m.true_overlap}};
    if (!m.e.accepted) {
      a["reason"] = m.e.reason;
      rej.push_back(std::move(a));
      continue;
    }
    const Vec2 truth = run.offsets[m.e.robot] - run.offsets[m.master];
    const double err_m = (m.e.transform.position - truth).norm();
    const double err_deg = std::abs(wrap_angle(m.e.transform.yaw)) * 180.0 / kPi;
    worst_m = std::max(worst_m, err_m);
    worst_deg = std::max(worst_deg, err_deg);
    a["x_m"] = m.e.transform.position.x;
    a["y_m"] = m.e.transform.position.y;
    a["yaw_rad"] = m.e.transform.yaw;
    a["error_m"] = err_m;
    a["error_deg"] = err_deg;
    acc.push_back(std::move(a));
  }
  j["accepted"] = std::move(acc);
  j["rejected"] = std::move(rej);
  if (!j["accepted"].empty()) {
    j["max_error_m"] = worst_m;
    j["max_error_deg"] = worst_deg;
  }
  return j;
}

void TeamNetwork::send(int robot, const agent::Outbox& outbox, double t) {
  for (const Message& m : outbox) radio_.send(m, positions_[robot], t);
}

bool TeamNetwork::step_fusion(double t) {
  if (!fusion_) return false;
  const bool was = fusion_->answered();
  for (const Message& m : fusion_->step(t, inboxes_[n_])) radio_.send(m, fusion_pos_, t);
  return !was && fusion_->answered();
}

std::optional<eval::RadioMetrics> TeamNetwork::metrics() const {
  if (!team_ && teams_.empty()) return std::nullopt;
  const sim::RadioStats& r = radio_.stats();
  eval::RadioMetrics m{r.sent,         r.delivered,       r.lost,
                       r.out_of_range, r.blocked,         r.queue_dropped,
                       r.bytes_sent,   r.bytes_delivered, r.bytes_sent_by_node,
                       std::nullopt};
  // One entry per node of the run (robots, then the fusion node), zeros included.
  m.bytes_sent_by_node.resize(inboxes_.size(), 0);
  if (!teams_.empty()) {
    team::DecodeStats d;
    for (const auto& tm : teams_) {
      const team::DecodeStats& x = tm->link().decode_stats();
      d.ok += x.ok;
      d.truncated += x.truncated;
      d.oversized += x.oversized;
      d.unknown_version += x.unknown_version;
      d.bad_checksum += x.bad_checksum;
      d.unknown_type += x.unknown_type;
      d.malformed += x.malformed;
    }
    m.decode = {{{"ok", d.ok},
                 {"truncated", d.truncated},
                 {"oversized", d.oversized},
                 {"unknown_version", d.unknown_version},
                 {"bad_checksum", d.bad_checksum},
                 {"unknown_type", d.unknown_type},
                 {"malformed", d.malformed}}};
  }
  return m;
}

}  // namespace swarmmap::runner
