// Runs the built swarmmap CLI as a user would and captures its exit status and output.
#pragma once

#include <string>
#include <vector>

namespace swarmmap::test {

struct CliResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `swarmmap ARGS...` from the repository root (arguments are shell-quoted).
CliResult run_cli(const std::vector<std::string>& args);
/// The repository root (for ../shared and worlds/).
std::string repo_root();
/// A fresh empty directory under the build tree's temporary folder.
std::string make_temp_dir(const std::string& tag);
/// True when ../shared is present beside the repository.
bool shared_present();

}  // namespace swarmmap::test
