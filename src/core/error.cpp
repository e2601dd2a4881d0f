#include "core/error.hpp"

namespace swarmmap {
namespace {
std::string located(const std::string& file, int line, const std::string& what) {
  if (file.empty()) return what;
  if (line <= 0) return file + ": " + what;
  return file + ":" + std::to_string(line) + ": " + what;
}
}  // namespace

Error::Error(std::string file, int line, const std::string& what)
    : std::runtime_error(located(file, line, what)),
      file_(std::move(file)),
      line_(line),
      message_(what) {}

Error::Error(const std::string& what) : std::runtime_error(what), message_(what) {}

}  // namespace swarmmap
