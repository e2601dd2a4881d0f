// Golden hashes (issue 14 item 33): the results of the team demo (scenarios/team-map1.yaml, its
// phases shortened as scripts/check_identical.sh shortens them) and of one thesis run
// (scenarios/thesis/p1-laser-s1-5min.yaml) are hashed file by file and compared with
// tests/golden/NAME.sha256, so that a change which alters results fails here, across versions,
// even when no other test's tolerance notices it.
//
// What is hashed: every file of the run directory except the renderings (plots/*.png and
// report.html, whose bytes belong to cairo, libpng and zlib as much as to swarmmap), with
// metrics.json's wall-clock keys (wall_time_s, real_time_factor) removed and the repository's
// path in scenario.resolved.yaml replaced by "<root>", so the hash does not depend on the
// machine, the checkout's place or the time the run took.
//
// Accepting a change on purpose: `scripts/update_golden.sh` (or SWARMMAP_UPDATE_GOLDEN=1 when
// running this test) rewrites tests/golden/*.sha256 from the current build; commit them with the
// reason for the change. docs/determinism.md says more.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "cli_harness.hpp"

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;

// sha256sum (coreutils) of one file: its 64 hex digits.
std::string sha256_of(const std::string& path) {
  const std::string cmd = "sha256sum '" + path + "'";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {};
  char buf[128] = {};
  const std::size_t n = std::fread(buf, 1, 64, p);
  pclose(p);
  return std::string(buf, n);
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
}

// The hashes of a run directory, by relative path, after the normalisation in the header.
std::map<std::string, std::string> hashes_of(const std::string& run_dir) {
  const std::string norm = run_dir + "-normalised";
  fs::create_directories(norm);
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(run_dir)) {
    if (!e.is_regular_file()) continue;
    const std::string rel = fs::relative(e.path(), run_dir).string();
    if (rel.rfind("plots/", 0) == 0 || rel == "report.html") continue;
    std::string text = slurp(e.path().string());
    if (rel == "metrics.json") {
      auto m = nlohmann::json::parse(text);
      m.erase("wall_time_s");
      m.erase("real_time_factor");
      text = m.dump(1);
    } else if (rel == "scenario.resolved.yaml") {
      replace_all(text, fs::weakly_canonical(repo_root()).string(), "<root>");
    }
    std::string flat = rel;
    std::replace(flat.begin(), flat.end(), '/', '_');
    const std::string copy = norm + "/" + flat;
    std::ofstream(copy, std::ios::binary) << text;
    out[rel] = sha256_of(copy);
  }
  return out;
}

std::string golden_path(const std::string& name) {
  return repo_root() + "/tests/golden/" + name + ".sha256";
}

std::map<std::string, std::string> read_golden(const std::string& name) {
  std::map<std::string, std::string> g;
  for (const auto& line : lines_of(slurp(golden_path(name)))) {
    if (line.empty() || line[0] == '#') continue;
    const auto sp = line.find("  ");
    if (sp != std::string::npos) g[line.substr(sp + 2)] = line.substr(0, sp);
  }
  return g;
}

void write_golden(const std::string& name, const std::vector<std::string>& args,
                  const std::map<std::string, std::string>& h) {
  std::ofstream f(golden_path(name));
  f << "# swarmmap";
  for (const auto& a : args) f << ' ' << a;
  f << "\n# rewritten by scripts/update_golden.sh; see tests/golden_outputs_test.cpp\n";
  for (const auto& [rel, hash] : h) f << hash << "  " << rel << '\n';
}

void check_golden(const std::string& name, std::vector<std::string> args) {
  const std::string out = make_temp_dir("golden-" + name) + "/run";
  args.insert(args.end(), {"--out", out, "--quiet"});
  const auto r = run_cli(args);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto now = hashes_of(out);
  ASSERT_GE(now.size(), 5u) << "a run directory with hardly any results";
  if (const char* u = std::getenv("SWARMMAP_UPDATE_GOLDEN"); u != nullptr && std::string(u) == "1") {
    std::vector<std::string> shown(args.begin(), args.end() - 3);  // without --out DIR --quiet
    write_golden(name, shown, now);
    std::printf("rewrote %s\n", golden_path(name).c_str());
    return;
  }
  const auto golden = read_golden(name);
  ASSERT_FALSE(golden.empty()) << golden_path(name)
                               << " is missing: run scripts/update_golden.sh";
  for (const auto& [rel, hash] : golden) {
    const auto it = now.find(rel);
    if (it == now.end()) {
      ADD_FAILURE() << name << ": " << rel << " is no longer written";
      continue;
    }
    EXPECT_EQ(it->second, hash) << name << ": " << rel
                                << " changed; if on purpose, run scripts/update_golden.sh";
  }
  for (const auto& [rel, hash] : now)
    EXPECT_TRUE(golden.count(rel)) << name << ": " << rel
                                   << " is new; if on purpose, run scripts/update_golden.sh";
}

TEST(GoldenOutputs, ThesisRun) {
  check_golden("thesis-p1-laser-s1-5min", {"run", "scenarios/thesis/p1-laser-s1-5min.yaml"});
}

TEST(GoldenOutputs, TeamDemo) {
  check_golden("team-map1",
               {"run", "scenarios/team-map1.yaml", "--set", "behaviour.mission.0.duration_s=60",
                "--set", "behaviour.mission.3.duration_s=300"});
}

}  // namespace
}  // namespace swarmmap::test
