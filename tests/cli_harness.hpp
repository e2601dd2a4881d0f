// Runs the built swarmmap CLI as a user would and captures its exit status and output.
#pragma once

#include <nlohmann/json.hpp>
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
/// The same from the directory cwd, after the shell commands `shell_prefix` (for example
/// "ulimit -f 8;"), which are not quoted.
CliResult run_cli_in(const std::string& cwd, const std::vector<std::string>& args,
                     const std::string& shell_prefix = "");
/// The repository root (for ../shared and worlds/).
std::string repo_root();
/// A fresh empty directory under the build tree's temporary folder.
std::string make_temp_dir(const std::string& tag);
/// True when ../shared is present beside the repository.
bool shared_present();
/// A file's whole text ("" when it cannot be read).
std::string slurp(const std::string& path);
/// metrics.json of a run directory.
nlohmann::json read_metrics(const std::string& run_dir);
/// events.jsonl of a run directory: one JSON object per line, in order.
std::vector<nlohmann::json> read_events(const std::string& run_dir);
/// `swarmmap ARGS... --out DIR --quiet` with DIR a fresh directory named after `tag`: expects
/// exit status 0 (a gtest expectation, with stderr) and returns DIR.
std::string run_into_temp(const std::string& tag, std::vector<std::string> args);
/// Two run directories hold the same results: metrics.json without its wall-clock keys, and
/// each of `files` byte for byte (a gtest expectation).
void expect_identical_runs(const std::string& a, const std::string& b,
                           const std::vector<std::string>& files);
/// A text's lines, without their newlines.
std::vector<std::string> lines_of(const std::string& text);
/// The fields of one CSV line; "..." quoted fields may hold commas and "" quotes.
std::vector<std::string> csv_fields(const std::string& line);

}  // namespace swarmmap::test
