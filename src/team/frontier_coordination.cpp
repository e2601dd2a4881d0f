#include "team/frontier_coordination.hpp"

#include <algorithm>
#include <cmath>

namespace swarmmap::team {

namespace {

std::int32_t to_mm(double m) {
  const double v = std::round(m * 1000.0);
  return static_cast<std::int32_t>(std::clamp(v, -2.0e9, 2.0e9));
}
std::uint16_t saturate_u16(double v) {
  if (!(v > 0.0)) return 0;
  return static_cast<std::uint16_t>(std::min(std::round(v), 65535.0));
}
Vec2 from_mm(std::int32_t x, std::int32_t y) {
  return {x / 1000.0, y / 1000.0};
}

}  // namespace

const ConfigTable<FrontierCoordinationConfig>& coordination_config_table() {
  static const ConfigTable<FrontierCoordinationConfig> table = [] {
    ConfigTable<FrontierCoordinationConfig> t;
    t.flag(
         "enabled", [](auto& c) -> auto& { return c.enabled; },
         "the master allocates frontiers (false: every robot explores alone on its team view)")
        .number(
            "period_s", [](auto& c) -> auto& { return c.period_s; }, 0.01, 3600.0,
            "members report their frontiers, and the master allocates, this often (s)")
        .number(
            "stale_after_s", [](auto& c) -> auto& { return c.stale_after_s; }, 0.01, 3600.0,
            "an assignment (or a member's report) older than this is not used: without a "
            "fresh assignment from its master a robot explores alone (s)")
        .integer(
            "targets_per_robot", [](auto& c) -> auto& { return c.allocation.targets_per_robot; }, 1,
            20, "targets the master assigns each robot, put in visiting order by ACS")
        .choice(
            "rule", [](auto& c) -> auto& { return c.allocation.rule; },
            std::vector<std::pair<std::string, AllocationRule>>{
                {"value_first", AllocationRule::ValueFirst},
                {"best_pair", AllocationRule::BestPair}},
            "value_first: the target of largest utility first, to the robot that reaches it "
            "cheapest, and each robot drives to its first target; best_pair: Burgard et al.'s "
            "largest U - beta V first, each robot choosing its own goal under the teammates' "
            "discount")
        .number(
            "keep_factor", [](auto& c) -> auto& { return c.allocation.keep_factor; }, 1.0, 1000.0,
            "value_first's hysteresis: a robot's current goal ranks with this times its utility "
            "and stays its target unless another is worth more")
        .number(
            "beta", [](auto& c) -> auto& { return c.allocation.beta; }, 0.0, 1000.0,
            "path cost weight against gain (m^2 per m; Burgard et al. 2005's beta)")
        .number(
            "keep_bonus_m2", [](auto& c) -> auto& { return c.allocation.keep_bonus_m2; }, 0.0,
            1000.0,
            "hysteresis: a robot's current goal scores this much more for its first target, so "
            "it keeps it unless another is better by more (m^2; 0: Burgard et al.'s plain rule)")
        .number(
            "release_utility", [](auto& c) -> auto& { return c.release_utility; }, 0.0, 2.0,
            "a new assignment makes a robot choose again only when its current goal's utility "
            "under the teammates' targets falls below this (above 1: at every new assignment)")
        .integer(
            "max_candidates", [](auto& c) -> auto& { return c.max_candidates; }, 1, 255,
            "frontiers a member reports (the best first; a 250-byte packet carries 18)");
    return t;
  }();
  return table;
}

FrontierReport to_wire(const RobotFrontiers& r, std::size_t max_candidates) {
  FrontierReport w;
  w.x_mm = to_mm(r.position_m.x);
  w.y_mm = to_mm(r.position_m.y);
  const std::size_t n = std::min(r.candidates.size(), max_candidates);
  for (std::size_t i = 0; i < n; ++i) {
    const FrontierCandidate& c = r.candidates[i];
    w.candidates.push_back({to_mm(c.position_m.x), to_mm(c.position_m.y),
                            saturate_u16(c.gain_m2 * 1e4), saturate_u16(c.path_cost_m * 100.0)});
  }
  return w;
}

RobotFrontiers from_wire(const FrontierReport& w, int robot) {
  RobotFrontiers r;
  r.robot = robot;
  r.position_m = from_mm(w.x_mm, w.y_mm);
  for (const FrontierCandidateWire& c : w.candidates)
    r.candidates.push_back({from_mm(c.x_mm, c.y_mm), c.gain_cm2 * 1e-4, c.cost_cm * 0.01});
  return r;
}

FrontierCoordinator::FrontierCoordinator(int id, FrontierCoordinationConfig config)
    : id_(id), cfg_(std::move(config)) {}

void FrontierCoordinator::set_coordinated(bool on, int master, double now_s) {
  if (on == coordinated_) return;
  coordinated_ = on;
  if (!on) {
    ++stats_.fallbacks;
    own_.clear();
    others_.clear();
    ++version_;
  }
  events_.push_back(
      {on ? CoordinationEvent::Kind::Coordinated : CoordinationEvent::Kind::Alone, now_s, master});
}

void FrontierCoordinator::apply(const FrontierAssignment& a, int from_master, double now_s) {
  have_ = true;
  from_master_ = from_master;
  term_ = a.term;
  received_s_ = now_s;
  // Own: every target, in visiting order. Others: each teammate's first target only, where it
  // is heading now; its later ones are plans the next allocation may change, and discounting
  // around all of them leaves a 5-robot team on a 5 m map with no utility anywhere (12 targets
  // with a 1.2 m reach), so every robot went to its nearest frontier, the same for neighbours.
  std::vector<Vec2> own, others;
  std::vector<int> seen;
  for (const AssignedTarget& t : a.targets) {
    if (t.robot == id_) {
      own.push_back(from_mm(t.x_mm, t.y_mm));
    } else if (std::find(seen.begin(), seen.end(), t.robot) == seen.end()) {
      seen.push_back(t.robot);
      others.push_back(from_mm(t.x_mm, t.y_mm));
    }
  }
  if (own != own_ || others != others_ || !coordinated_) ++version_;
  own_ = std::move(own);
  others_ = std::move(others);
  set_coordinated(true, from_master, now_s);
}

void FrontierCoordinator::step(double now_s, TeamMapping& team, const RobotFrontiers& mine) {
  const DsctNode& node = team.node();
  const bool master = node.role() == Role::Master;
  for (const Received& r : team.take_other_packets()) {
    if (const auto* rep = std::get_if<FrontierReport>(&r.packet.payload)) {
      if (!master) continue;
      reports_[r.packet.sender] = {from_wire(*rep, r.packet.sender), now_s};
      ++stats_.reports_received;
    } else if (const auto* as = std::get_if<FrontierAssignment>(&r.packet.payload)) {
      // Only the master this robot follows, in its current term, assigns.
      if (master || r.packet.sender != node.master() || as->term != node.term()) continue;
      ++stats_.assignments_received;
      apply(*as, r.packet.sender, now_s);
    }
  }
  if (!master) reports_.clear();

  if (now_s >= next_s_) {
    next_s_ = now_s + cfg_.period_s;
    if (master) {
      std::vector<RobotFrontiers> all{mine};
      all.front().robot = id_;
      for (const Member& m : node.members()) {
        if (m.id == id_) continue;
        const auto it = reports_.find(m.id);
        if (it != reports_.end() && now_s - it->second.t_s <= cfg_.stale_after_s)
          all.push_back(it->second.report);
      }
      if (cfg_.allocation.rule == AllocationRule::ValueFirst)
        for (RobotFrontiers& r : all) {
          // The robot's claim is the master's last first target for it, while reported: a
          // report was sent before the last assignment reached the robot and names the goal it
          // had then, so taking that as its claim handed the robot its old goal back, one
          // round out of two (map 1, 5 robots: goals switched every second).
          const auto last = last_first_.find(r.robot);
          if (last == last_first_.end()) continue;
          auto near = r.candidates.end();
          double best_d = kClaimRadiusM;
          for (auto it = r.candidates.begin(); it != r.candidates.end(); ++it)
            if (const double d = (it->position_m - last->second).norm(); d <= best_d)
              best_d = d, near = it;
          if (near != r.candidates.end()) std::rotate(r.candidates.begin(), near, near + 1);
        }
      const std::vector<RobotAssignment> plan = allocate_frontiers(all, cfg_.allocation);
      last_first_.clear();
      for (const RobotAssignment& ra : plan)
        if (!ra.targets_m.empty()) last_first_[ra.robot] = ra.targets_m.front();
      FrontierAssignment a;
      a.term = node.term();
      const std::size_t room = max_assigned_targets(cfg_.packet_bytes);
      for (const RobotAssignment& ra : plan)
        for (const Vec2& t : ra.targets_m)
          if (a.targets.size() < room)
            a.targets.push_back({static_cast<std::uint16_t>(ra.robot), to_mm(t.x), to_mm(t.y)});
      ++stats_.allocations;
      if (node.members().size() > 1) team.send(Transport::kBroadcast, a);
      apply(a, id_, now_s);
    } else if (node.accepted() && node.master() >= 0 && node.master() != id_) {
      const int to = team.address_of(node.master());
      if (to >= 0 &&
          team.send(to, to_wire(mine, std::min(static_cast<std::size_t>(cfg_.max_candidates),
                                               max_report_candidates(cfg_.packet_bytes)))))
        ++stats_.reports_sent;
    }
  }

  // Valid only from the current master, of its term, and fresh.
  const bool valid = have_ && from_master_ == node.master() && node.master() >= 0 &&
                     term_ == node.term() && now_s - received_s_ <= cfg_.stale_after_s;
  if (!valid) set_coordinated(false, node.master(), now_s);
}

}  // namespace swarmmap::team
