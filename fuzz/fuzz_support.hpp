// Shared by the fuzz targets (fuzz/targets/*.cpp): each target feeds one input to one loader the
// way a user's file reaches it. A swarmmap::Error is the loader refusing bad input, which is the
// promised outcome; anything else escaping (another exception, a sanitizer report, an
// allocation beyond libFuzzer's limit) is a defect the fuzzer reports.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace swarmmap::fuzz {

/// The input as text (bytes kept as they are, NULs included).
inline std::string as_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

/// Writes the input to a file of this process named `name` (in a private temporary directory,
/// made once) and returns its path, for loaders that read only from files.
std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name);
/// The private temporary directory of this process.
const std::string& scratch_dir();

/// True when SWARMMAP_FUZZ_VERBOSE is set: each refusal is printed (to see what seeds reach).
bool verbose();

/// Runs `load` on one input: returns normally when it succeeds or throws swarmmap::Error with a
/// one-line message; aborts (a finding) when the message is empty.
template <typename F>
void expect_loaded_or_refused(F&& load) {
  try {
    load();
    if (verbose()) std::fprintf(stderr, "loaded\n");
  } catch (const Error& e) {
    if (std::string(e.what()).empty()) __builtin_trap();
    if (verbose()) std::fprintf(stderr, "refused: %s\n", e.what());
  }
}

}  // namespace swarmmap::fuzz
