#include "agent/mission.hpp"

#include <cmath>

#include "core/error.hpp"

namespace swarmmap::agent {

const char* to_string(MissionPhase p) {
  switch (p) {
    case MissionPhase::Scan:
      return "scan";
    case MissionPhase::Explore:
      return "explore";
    case MissionPhase::Share:
      return "share";
    case MissionPhase::Plan:
      return "plan";
    case MissionPhase::Follow:
      return "follow";
    case MissionPhase::Done:
      return "done";
  }
  return "?";
}

std::optional<MissionPhase> mission_phase_from(const std::string& name) {
  for (MissionPhase p : {MissionPhase::Scan, MissionPhase::Explore, MissionPhase::Share,
                         MissionPhase::Plan, MissionPhase::Follow, MissionPhase::Done})
    if (name == to_string(p)) return p;
  return std::nullopt;
}

Mission::Mission(std::vector<PhaseSpec> phases) : phases_(std::move(phases)) {
  for (const PhaseSpec& p : phases_)
    if (!(p.duration_s >= 0)) throw Error("mission: phase durations must be >= 0 s");
  // Leading zero-length timed phases are skipped (an explore of 0 s is no exploring at all).
  while (index_ < phases_.size() && phases_[index_].duration_s <= 0 &&
         phases_[index_].phase != MissionPhase::Plan)
    ++index_;
  current_ = index_ < phases_.size() ? phases_[index_].phase : MissionPhase::Done;
}

bool Mission::has(MissionPhase p) const {
  for (const PhaseSpec& s : phases_)
    if (s.phase == p) return true;
  return false;
}

bool Mission::update(double t_s, bool finished) {
  if (index_ >= phases_.size()) return false;
  const PhaseSpec& p = phases_[index_];
  const bool plan = p.phase == MissionPhase::Plan;
  const bool time_up = !plan && t_s >= start_s_ + p.duration_s;
  if (!finished && !time_up) return false;
  timed_out_ = time_up && !finished;
  ++index_;
  start_s_ = t_s;
  current_ = index_ < phases_.size() ? phases_[index_].phase : MissionPhase::Done;
  return true;
}

}  // namespace swarmmap::agent
