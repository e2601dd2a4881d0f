#include "fuzz_support.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace swarmmap::fuzz {

const std::string& scratch_dir() {
  // Never destroyed: the exit handler that removes the directory runs after static destructors.
  static const std::string* dir = [] {
    auto* d =
        new std::string((std::filesystem::temp_directory_path() / "swarmmap-fuzz-XXXXXX").string());
    if (!mkdtemp(d->data())) std::abort();
    // Removed at exit so that a long fuzzing session leaves nothing behind.
    std::atexit([] { std::filesystem::remove_all(scratch_dir()); });
    return d;
  }();
  return *dir;
}

bool verbose() {
  static const bool v = std::getenv("SWARMMAP_FUZZ_VERBOSE") != nullptr;
  return v;
}

std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = scratch_dir() + "/" + name;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  f.close();
  if (!f) std::abort();
  return path;
}

}  // namespace swarmmap::fuzz
