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
  current_ = phase_at(0.0);
}

MissionPhase Mission::phase_at(double t_s) const {
  double end = 0.0;
  for (const PhaseSpec& p : phases_) {
    end += p.duration_s;
    if (t_s < end) return p.phase;
  }
  return MissionPhase::Done;
}

bool Mission::update(double t_s) {
  const MissionPhase p = phase_at(t_s);
  const bool changed = p != current_;
  current_ = p;
  return changed;
}

}  // namespace swarmmap::agent
