#include "core/io_error.hpp"

#include <cstring>

namespace swarmmap {

std::string errno_text(int err) {
  std::string s = std::strerror(err);
  if (const char* name = strerrorname_np(err)) s += std::string(" (") + name + ")";
  return s;
}

IoError::IoError(std::string path, const std::string& action, int err)
    : std::runtime_error(path + ": " + action + ": " + errno_text(err)),
      path_(std::move(path)),
      errno_(err) {}

}  // namespace swarmmap
