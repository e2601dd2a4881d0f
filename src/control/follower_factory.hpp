// Makes a follower by name: "thesis_pid", "lqr", "pure_pursuit", "pose".
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "control/path_follower.hpp"

namespace swarmmap::control {

std::unique_ptr<PathFollower> make_follower(const std::string& name, const DriveLimits& drive);
const std::vector<std::string>& follower_names();

}  // namespace swarmmap::control
