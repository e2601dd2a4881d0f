#include "agent/mission_phases.hpp"

#include <fmt/format.h>

#include <string_view>

namespace swarmmap::agent {

namespace {

explore::GoalState goal_state(const Navigator& n) {
  switch (n.state()) {
    case NavigationState::Reached:
      return explore::GoalState::Reached;
    case NavigationState::Failed:
      return explore::GoalState::Failed;
    case NavigationState::Idle:
      return explore::GoalState::None;
    default:
      return explore::GoalState::Driving;
  }
}

// explore: the explorer drives (or names goals the explore navigator drives to); readings go
// into the robot's map; it ends at its time limit or when the explorer says exploring is over.
class ExplorePhase final : public PhaseHandler {
 public:
  bool explores() const override { return true; }
  bool finished(AgentState& s, const StepInput&) const override {
    return s.exploration_end.has_value();
  }
  // An explorer that ends by itself gets `time_up` when the phase's time runs out first. The
  // thesis explorer never ends (its runs stop at their time, and their outputs stay as they were).
  void timed_out(AgentState& s, const StepInput& in) const override {
    if (s.exploration_end || std::string_view(s.explorer->kind()) == "thesis") return;
    const Pose2 p = s.estimate();
    EventData data;
    data.text("reason", "time_up")
        .text("why", "the explore phase's time ran out")
        .num("t_s", in.t_s)
        .num("where_x_m", p.position.x)
        .num("where_y_m", p.position.y);
    s.exploration_end = explore::ExplorationEnd{
        "time_up", fmt::format("the explore phase's time ran out at {:.1f} s", in.t_s), data};
    s.event(AgentEventKind::ExplorationEnd,
            s.exploration_end->reason + ": " + s.exploration_end->detail, std::move(data));
  }
  WheelCommand step(AgentState& s, const StepInput& in) const override {
    // The robot's own map, or for a team robot its view with the team's fused grid.
    const mapping::Map& map = s.explore_map();
    const explore::ExplorerOutput out =
        s.explorer->explore({in.frame, in.heading, s.estimate(), map, s.explore_feedback});
    if (out.emergency_brake) s.event(AgentEventKind::EmergencyBrake, "emergency_brake");
    if (out.segment_end) {
      const double d = s.estimator->end_segment();
      if (out.thesis_node) {
        const explore::ThesisNode& n = *out.thesis_node;
        s.nodes = n.node;
        AgentEvent e;
        e.kind = AgentEventKind::Node;
        e.estimate = s.estimate();
        e.detail = n.reason;
        e.thesis_node = ThesisNodePayload{n.node, d, n.turn_steps_45, n.readings_cm};
        s.events.push_back(std::move(e));
      }
    }
    s.straight = out.straight;
    for (const explore::ExplorerEvent& e : out.events)
      s.event(e.kind == explore::ExplorerEvent::Kind::Goal ? AgentEventKind::ExplorationGoal
                                                           : AgentEventKind::ExplorationWait,
              e.detail, e.data);
    if (out.end && !s.exploration_end) {
      s.exploration_end = out.end;
      s.event(AgentEventKind::ExplorationEnd, out.end->reason + ": " + out.end->detail,
              out.end->data);
    }
    WheelCommand cmd = out.command;
    if (out.goal) cmd = drive_to(s, in, map, *out.goal, out.route, out.route_id);
    // Thesis: obstacle points at every step while driving and turning.
    if (in.take_points) s.insert_readings(in.frame, false);
    return cmd;
  }

 private:
  // A goal of the explorer: planned on the map explored (own, or the team view), replanned when the
  // goal moves. A route of the explorer's own (its costmap) is followed as given, anew when it
  // changes.
  static WheelCommand drive_to(AgentState& s, const StepInput& in, const mapping::Map& map,
                               Vec2 goal, const std::vector<Vec2>* route, int route_id) {
    Navigator& nav = s.explore_navigator;
    if (route) {
      if (!s.explore_goal || !(*s.explore_goal == goal) || s.explore_route_id != route_id) {
        s.explore_goal = goal;
        s.explore_route_id = route_id;
        nav.follow(*route, s.estimate(), goal);
      }
    } else if (!s.explore_goal || !(*s.explore_goal == goal)) {
      s.explore_goal = goal;
      nav.start(map, s.estimate(), goal);
    }
    WheelCommand cmd{};
    if (!nav.done())
      cmd = nav.step(map, s.estimate(), in.dt_s, in.frame.bumper[0] || in.frame.bumper[1],
                     s.front(in.frame));
    s.explore_feedback = {goal_state(nav), nav.end_reason(), nav.blocked_at()};
    return cmd;
  }
};

// share: the robot's map goes to the fusion node (again every resend period, the radio may lose
// it) until the merged map comes back.
class SharePhase final : public PhaseHandler {
 public:
  void enter(AgentState& s, const StepInput& in) const override {
    if (s.deployment.fusion_node >= 0)
      s.send_map(in.t_s, in.outbox);
    else
      s.event(AgentEventKind::Share, "no fusion node to share with");
  }
  bool finished(AgentState& s, const StepInput& in) const override {
    const bool got = s.receive_merged_map(in.inbox);
    if (!got && s.deployment.fusion_node >= 0 && in.t_s - s.last_sent_s >= s.kShareResendS)
      s.send_map(in.t_s, in.outbox);
    return got;
  }
  void timed_out(AgentState& s, const StepInput&) const override {
    s.event(AgentEventKind::Share,
            "no merged map within the share phase's time limit: planning on the robot's own map");
  }
};

// plan: the route to the goal, planned when entered; it ends at once.
class PlanPhase final : public PhaseHandler {
 public:
  void enter(AgentState& s, const StepInput& in) const override { s.plan(in.t_s); }
  bool finished(AgentState&, const StepInput&) const override { return true; }
};

// follow: the navigator follows the route (planning first if no plan phase did), mapping on
// the way; it ends when the navigator does, or at its time limit.
class FollowPhase final : public PhaseHandler {
 public:
  void enter(AgentState& s, const StepInput& in) const override {
    if (!s.outcome.planned) s.plan(in.t_s);
  }
  bool finished(AgentState& s, const StepInput&) const override { return s.navigator.done(); }
  void timed_out(AgentState& s, const StepInput& in) const override {
    s.end_navigation(in.t_s,
                     fmt::format("timeout: the follow phase's {:.0f} s ran out",
                                 in.t_s - s.outcome.planned_at_s),
                     false);
  }
  WheelCommand step(AgentState& s, const StepInput& in) const override {
    s.straight = false;
    if (s.navigator.done()) return {};
    // Keep mapping on the way: what the robot senses now (another robot, a wall the shared
    // map missed) enters the map the next replan uses.
    if (in.take_points) s.insert_readings(in.frame, true);
    const WheelCommand cmd =
        s.navigator.step(*s.nav_map, s.estimate(), in.dt_s,
                         in.frame.bumper[0] || in.frame.bumper[1], s.front(in.frame));
    if (s.navigator.replans() != s.outcome.replans) {
      s.outcome.replans = s.navigator.replans();
      s.event(AgentEventKind::Route, fmt::format("replanned ({}): {:.2f} m", s.outcome.replans,
                                                 s.navigator.current_plan().length_m));
    }
    if (s.navigator.done())
      s.end_navigation(in.t_s, s.navigator.end_reason(),
                       s.navigator.state() == NavigationState::Reached);
    return cmd;
  }
};

// done: the robot stands; a route planned but never followed is closed with its reason.
class DonePhase final : public PhaseHandler {
 public:
  void enter(AgentState& s, const StepInput& in) const override {
    if (s.outcome.planned && s.outcome.end_reason.empty())
      s.end_navigation(in.t_s, "not followed: the mission has no follow phase", false);
  }
};

// scan: reserved (rejected when read); it explores in name only.
class ScanPhase final : public PhaseHandler {
 public:
  bool explores() const override { return true; }
};

}  // namespace

const PhaseHandler& phase_handler(MissionPhase p) {
  static const ScanPhase scan;
  static const ExplorePhase explore;
  static const SharePhase share;
  static const PlanPhase plan;
  static const FollowPhase follow;
  static const DonePhase done;
  switch (p) {
    case MissionPhase::Scan:
      return scan;
    case MissionPhase::Explore:
      return explore;
    case MissionPhase::Share:
      return share;
    case MissionPhase::Plan:
      return plan;
    case MissionPhase::Follow:
      return follow;
    case MissionPhase::Done:
      return done;
  }
  return done;
}

}  // namespace swarmmap::agent
