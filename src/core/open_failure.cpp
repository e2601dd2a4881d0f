#include "core/open_failure.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace swarmmap {

std::string open_failure_reason(const std::string& path) {
  const int err = errno;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return "file does not exist";
  if (std::filesystem::is_directory(path, ec)) return "cannot open file (a directory)";
  return std::string("cannot open file (") + (err ? std::strerror(err) : "unreadable") + ")";
}

}  // namespace swarmmap
