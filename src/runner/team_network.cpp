#include "runner/team_network.hpp"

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
}

void TeamNetwork::deliver(double t, const sim::Simulator& sim) {
  for (int i = 0; i < n_; ++i) positions_[i] = sim.true_pose(i).position;
  if (team_) positions_[n_] = fusion_pos_;
  for (auto& in : inboxes_) in.clear();
  radio_.deliver(t, positions_, inboxes_);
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
  if (!team_) return std::nullopt;
  const sim::RadioStats& r = radio_.stats();
  eval::RadioMetrics m{r.sent,         r.delivered,       r.lost,
                       r.out_of_range, r.blocked,         r.queue_dropped,
                       r.bytes_sent,   r.bytes_delivered, r.bytes_sent_by_node};
  // One entry per node of the run (robots, then the fusion node), zeros included.
  m.bytes_sent_by_node.resize(inboxes_.size(), 0);
  return m;
}

}  // namespace swarmmap::runner
