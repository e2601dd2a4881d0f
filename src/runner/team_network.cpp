#include "runner/team_network.hpp"

#include <fmt/format.h>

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
  for (int i = 0; i < n_; ++i) {
    const auto* g = dynamic_cast<const mapping::OccupancyGridMap*>(&run.agents[i]->map());
    if (!g)
      throw Error(s.path, 0,
                  fmt::format("team.protocol dsct: robot '{}' has no occupancy grid to share "
                              "(behaviour.mapping.kind: grid)",
                              run.names[i]));
    tc.grid = g->grid().config();
    transports_.push_back(std::make_unique<RadioTransport>(radio_, i, r.packet_bytes));
    // The known start poses: every robot's frame origin (its first GPS fix) in the world.
    teams_.push_back(
        std::make_unique<team::TeamMapping>(*transports_.back(), i, run.offsets, tc, 0.0));
  }
}

void TeamNetwork::deliver(double t, const sim::Simulator& sim) {
  for (int i = 0; i < n_; ++i) positions_[i] = sim.true_pose(i).position;
  if (team_) positions_[n_] = fusion_pos_;
  for (auto& in : inboxes_) in.clear();
  radio_.deliver(t, positions_, inboxes_);
  for (std::size_t i = 0; i < transports_.size(); ++i) {
    transports_[i]->accept(inboxes_[i]);
    transports_[i]->set_now(positions_[i], t);
  }
}

void TeamNetwork::step_team(int robot, double t, const agent::Agent& agent) {
  if (teams_.empty()) return;
  const auto& g = static_cast<const mapping::OccupancyGridMap&>(agent.map());
  teams_[robot]->step(t, g.grid());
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
