#include "cli_harness.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <unistd.h>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace swarmmap::test {
namespace {
std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q += "'\\''";
    else
      q += c;
  }
  return q + "'";
}
}  // namespace

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

nlohmann::json read_metrics(const std::string& run_dir) {
  return nlohmann::json::parse(slurp(run_dir + "/metrics.json"));
}

std::vector<nlohmann::json> read_events(const std::string& run_dir) {
  std::vector<nlohmann::json> events;
  for (const std::string& line : lines_of(slurp(run_dir + "/events.jsonl")))
    if (!line.empty()) events.push_back(nlohmann::json::parse(line));
  return events;
}

std::string run_into_temp(const std::string& tag, std::vector<std::string> args) {
  const std::string out = make_temp_dir(tag);
  args.insert(args.end(), {"--out", out, "--quiet"});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

void expect_identical_runs(const std::string& a, const std::string& b,
                           const std::vector<std::string>& files) {
  auto ma = read_metrics(a), mb = read_metrics(b);
  for (auto* m : {&ma, &mb}) {
    m->erase("wall_time_s");
    m->erase("real_time_factor");
  }
  EXPECT_EQ(ma, mb);
  for (const std::string& f : files) EXPECT_EQ(slurp(a + "/" + f), slurp(b + "/" + f)) << f;
}

std::string repo_root() {
  return SWARMMAP_ROOT;
}

bool shared_present() {
  return std::filesystem::exists(repo_root() + "/../shared/thesis/FACTS.md");
}

std::string make_temp_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("swarmmap-test-" + tag + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir.string();
}

CliResult run_cli(const std::vector<std::string>& args) {
  return run_cli_in(repo_root(), args);
}

CliResult run_cli_in(const std::string& cwd, const std::vector<std::string>& args,
                     const std::string& shell_prefix) {
  const std::string dir = make_temp_dir("cli");
  std::string cmd;
  cmd.append("cd ")
      .append(quote(cwd))
      .append(" && ")
      .append(shell_prefix)
      .append(quote(SWARMMAP_CLI));
  for (const auto& a : args) cmd.append(" ").append(quote(a));
  cmd.append(" >")
      .append(quote(dir + "/out"))
      .append(" 2>")
      .append(quote(dir + "/err"))
      .append(" </dev/null");
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(dir + "/out");
  r.err = slurp(dir + "/err");
  std::filesystem::remove_all(dir);
  return r;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string l; std::getline(ss, l);) out.push_back(l);
  return out;
}

std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> f;
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cur += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      f.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  f.push_back(cur);
  return f;
}

}  // namespace swarmmap::test
