#include "control/follower_factory.hpp"

#include "control/lqr_follower.hpp"
#include "control/pose_controller.hpp"
#include "control/pure_pursuit_follower.hpp"
#include "control/thesis_pid_follower.hpp"
#include "core/error.hpp"

namespace swarmmap::control {

const std::vector<std::string>& follower_names() {
  static const std::vector<std::string> names{"thesis_pid", "lqr", "pure_pursuit", "pose"};
  return names;
}

std::unique_ptr<PathFollower> make_follower(const std::string& name, const DriveLimits& drive) {
  if (name == "thesis_pid") return std::make_unique<ThesisPidFollower>(drive);
  if (name == "lqr") return std::make_unique<LqrFollower>(drive);
  if (name == "pure_pursuit") return std::make_unique<PurePursuitFollower>(drive);
  if (name == "pose") return std::make_unique<PoseController>(drive);
  throw Error("unknown controller '" + name + "' (thesis_pid, lqr, pure_pursuit, pose)");
}

}  // namespace swarmmap::control
