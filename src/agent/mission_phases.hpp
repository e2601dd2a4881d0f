// The mission's phases, each in one handler (mission_phases.cpp): what the brain does when a
// phase begins, how it knows the phase is finished, what a phase ended by its time limit leaves
// behind, and what it drives each step. The Agent only dispatches to the current phase's handler.
#pragma once

#include "agent/agent_state.hpp"
#include "agent/mission.hpp"

namespace swarmmap::agent {

class PhaseHandler {
 public:
  virtual ~PhaseHandler() = default;
  /// The phase explores (the estimator keeps to straight segments, no route map yet).
  virtual bool explores() const { return false; }
  /// The phase begins (after end_exploration() unless it explores).
  virtual void enter(AgentState&, const StepInput&) const {}
  /// Whether the brain has finished the phase (checked every step before the mission advances).
  virtual bool finished(AgentState&, const StepInput&) const { return false; }
  /// The phase ran out of time without finishing.
  virtual void timed_out(AgentState&, const StepInput&) const {}
  /// One control step within the phase.
  virtual WheelCommand step(AgentState& s, const StepInput&) const {
    s.straight = false;
    return {};
  }
};

/// The handler of each phase.
const PhaseHandler& phase_handler(MissionPhase phase);

}  // namespace swarmmap::agent
