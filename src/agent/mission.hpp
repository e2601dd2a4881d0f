// A robot's mission: a sequence of phases (scan -> explore -> share -> plan -> follow -> done),
// built from the scenario's behaviour spec. A phase ends when its time is up or when the brain
// says it is finished, whichever comes first:
//   explore  runs for duration_s (the thesis explorer, whose start scan is part of it);
//   share    sends the robot's points to the fusion node and waits for the merged map; its
//            duration_s is a time limit (default: no limit);
//   plan     plans the route to the goal and ends at once (duration_s is not used);
//   follow   follows the route to the goal; duration_s is a time limit (default: no limit);
//   done     the robot stands still (implied after the last phase).
// `scan` is reserved for a separate scanning phase; it is rejected when read.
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
  double duration_s = 0.0;  ///< s: explore's length, share's and follow's time limit (may be inf)
};

class Mission {
 public:
  /// Phases in order; Done is implied after the last. An Error for negative durations.
  explicit Mission(std::vector<PhaseSpec> phases);

  /// Advances to mission time t (s since the start): the current phase ends when its time is
  /// up or `finished` (the brain completed it); returns true when the phase changed. Several
  /// zero-length phases are not skipped over at once: each is entered for one step.
  bool update(double t_s, bool finished = false);
  MissionPhase phase() const { return current_; }
  /// Mission time at which the current phase began (s).
  double phase_start_s() const { return start_s_; }
  /// The previous phase ended by its time limit (not by finishing).
  bool last_timed_out() const { return timed_out_; }
  /// Whether some phase of the mission is `p`.
  bool has(MissionPhase p) const;
  const std::vector<PhaseSpec>& phases() const { return phases_; }

 private:
  std::vector<PhaseSpec> phases_;
  std::size_t index_ = 0;
  MissionPhase current_ = MissionPhase::Done;
  double start_s_ = 0.0;
  bool timed_out_ = false;
};

}  // namespace swarmmap::agent
