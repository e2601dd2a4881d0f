// What a brain did in a step, for the recorder (events.jsonl) and the metrics. The generic part
// is what any brain reports (a kind, the estimate, a line of text); what only the thesis explorer
// has (node number, segment length, turn, ring readings) rides in its own payload.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/event_data.hpp"
#include "core/pose2.hpp"

namespace swarmmap::agent {

enum class AgentEventKind {
  Node,             ///< the thesis explorer's node (payload: thesis_node)
  EmergencyBrake,   ///< the thesis prototype 2's brake
  MissionPhase,     ///< a new mission phase (detail: its name)
  Route,            ///< a route planned or replanned
  Navigation,       ///< the plan-and-follow part ended (detail: why)
  Share,            ///< team map sharing
  ExplorationEnd,   ///< the explorer said exploring is over (detail: reason and what)
  ExplorationGoal,  ///< the explorer chose a new goal (data: the choice's figures)
  ExplorationWait,  ///< the explorer waits (data: why)
};

/// The thesis explorer's node (FACTS.md 3): the segment closed there and the turn decided.
struct ThesisNodePayload {
  std::int64_t node = 0;   ///< 1-based
  double segment_m = 0.0;  ///< length of the segment just closed (m)
  int turn_steps_45 = 0;   ///< the turn decided (45 deg steps)
  /// The readings the decision was made on (cm from the centre, ds_0..ds_5).
  std::array<double, 6> readings_cm{};
};

struct AgentEvent {
  AgentEventKind kind = AgentEventKind::MissionPhase;
  Pose2 estimate;      ///< the estimate after the event (robot frame, m, rad)
  std::string detail;  ///< what happened (Node: the turn rule that decided)
  std::optional<ThesisNodePayload> thesis_node;  ///< Node events only
  EventData data;  ///< a generic payload (events.jsonl `data`), empty for the thesis's events
};

}  // namespace swarmmap::agent
