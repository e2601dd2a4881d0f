// Test support: a fresh temporary directory to write small (often deliberately broken) input
// files into, removed when the object goes away. Header-only; used by the *_test.cpp files.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>

namespace swarmmap::world {

class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    dir_ = std::filesystem::temp_directory_path() /
           ("swarmmap-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// Writes `content` (bytes) to name inside the directory; returns the full path.
  std::string write(const std::string& name, const std::string& content) const {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << content;
    return p.string();
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

 private:
  std::filesystem::path dir_;
};

/// The repository root (tests run with SWARMMAP_ROOT defined by CMake).
inline std::string repo_path(const std::string& rel) {
  return std::string(SWARMMAP_ROOT) + "/" + rel;
}
inline bool shared_present() {
  return std::filesystem::exists(repo_path("../shared/thesis/maps.yaml"));
}

}  // namespace swarmmap::world
