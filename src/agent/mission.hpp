// A robot's mission: a sequence of phases (scan -> explore -> share -> plan -> follow -> done),
// each ending at a mission time, built from the scenario's behaviour spec. The phases the current
// brain can run are Explore (with the thesis explorer, whose start scan is part of it) and Done;
// a spec naming another phase is rejected when read (config reading), not run half-way.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarmmap::agent {

enum class MissionPhase { Scan, Explore, Share, Plan, Follow, Done };

const char* to_string(MissionPhase p);
/// The phase named by text ("explore"); nullopt for an unknown name.
std::optional<MissionPhase> mission_phase_from(const std::string& name);

struct PhaseSpec {
  MissionPhase phase = MissionPhase::Explore;
  double duration_s = 0.0;  ///< s of mission time; the last phase before Done may be infinite
};

class Mission {
 public:
  /// Phases in order; Done is implied after the last. An Error for negative durations.
  explicit Mission(std::vector<PhaseSpec> phases);

  /// The phase at mission time t (s since the start).
  MissionPhase phase_at(double t_s) const;
  /// Advances to time t; returns true when the phase changed.
  bool update(double t_s);
  MissionPhase phase() const { return current_; }
  const std::vector<PhaseSpec>& phases() const { return phases_; }

 private:
  std::vector<PhaseSpec> phases_;
  MissionPhase current_;
};

}  // namespace swarmmap::agent
