// What a command leaves on disk (issue 14 items 6, 7, 26-29): a failed command writes nothing; a
// run directory never mixes two runs (an earlier run is refused unless --force, which clears it
// once the scenario is valid); kill -9 leaves only whole lines and whole files; a write that
// fails is exit 74 naming the file and the system's reason, with no temporary file left; and
// outputs naming a symbolic link, a FIFO, a device or `-` are written through, never replaced.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "cli_harness.hpp"

extern char** environ;

namespace swarmmap::test {
namespace {

namespace fs = std::filesystem;

constexpr int kIoExit = 74;

std::vector<std::string> entries(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    names.push_back(e.path().lexically_relative(dir).string());
  std::sort(names.begin(), names.end());
  return names;
}

// Every regular file of a directory with its bytes.
std::map<std::string, std::string> snapshot(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[e.path().lexically_relative(dir).string()] = slurp(e.path().string());
  return files;
}

std::string write_scenario(const std::string& dir, const std::string& name,
                           const std::string& body) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << body;
  return p;
}

std::string thesis_scenario(const std::string& dir, const std::string& start) {
  return write_scenario(dir, "s.yaml",
                        "world: " + repo_root() +
                            "/worlds/thesis-map1.yaml\nduration_s: 20\nrobots:\n"
                            "  - {name: r0, profile: thesis-webots, start: " +
                            start + "}\n");
}

// A directory in which nothing can be created: sysfs refuses new entries even to root (who
// ignores permission bits); anyone else gets a directory without write permission.
std::string unwritable_dir() {
  if (::geteuid() == 0) return "/sys";
  const std::string d = make_temp_dir("unwritable");
  fs::permissions(d, fs::perms::owner_read | fs::perms::owner_exec);
  return d;
}

// ---- item 6 / 26: a failed command writes nothing -------------------------------------------

TEST(RunDirectory, RejectedScenariosLeaveNoDirectory) {
  const std::string d = make_temp_dir("rejected");
  // An unknown start, a start inside the outer wall, a start outside the world.
  for (const std::string start : {"nosuch", "[2.5, 0.0, 0.0]", "[40, 40, 0]"}) {
    const auto r = run_cli({"run", thesis_scenario(d, start), "--out", d + "/out", "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << start << ": " << r.err;
    EXPECT_FALSE(fs::exists(d + "/out")) << start;
  }
  // A brain that cannot be built (an explorer needing a map kind the scenario does not give).
  const std::string brain =
      write_scenario(d, "brain.yaml",
                     "world: " + repo_root() +
                         "/worlds/thesis-map1.yaml\nduration_s: 5\nrobots:\n  - {start: section1}\n"
                         "behaviour:\n  explorer: {kind: frontier}\n");
  const auto r = run_cli({"run", brain, "--out", d + "/out", "--quiet"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("needs behaviour.mapping.kind: occupancy_grid"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(RunDirectory, ARejectedRerunLeavesTheEarlierRunAsItWas) {
  const std::string d = make_temp_dir("rerun-rejected");
  const std::string out = d + "/out";
  ASSERT_EQ(run_cli({"run", thesis_scenario(d, "section1"), "--out", out, "--quiet"}).exit_code, 0);
  const auto before = snapshot(out);
  ASSERT_TRUE(before.count("scenario.resolved.yaml"));
  // Rejected with and without --force: --force clears only once the scenario is valid.
  for (const bool force : {false, true}) {
    std::vector<std::string> args{"run", thesis_scenario(d, "nosuch"), "--out", out, "--quiet"};
    if (force) args.push_back("--force");
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_NE(r.err.find(force ? "has no start 'nosuch'" : "holds an earlier run"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(snapshot(out), before) << "force " << force;
  }
}

TEST(RunDirectory, ARejectedLiveRunLeavesNoDirectory) {
  // --serve makes the directory before the run (the server needs it) and validates the scenario
  // on the run's thread: a rejected scenario takes the directory away again.
  if (!fs::exists(repo_root() + "/web/dist/index.html")) GTEST_SKIP() << "web/dist not built";
  const std::string d = make_temp_dir("serve-rejected");
  const auto r = run_cli({"run", thesis_scenario(d, "nosuch"), "--out", d + "/out", "--quiet",
                          "--serve", "--port", "0"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("has no start 'nosuch'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));
}

TEST(RunDirectory, PlanThatCannotWriteItsPngWritesNoJson) {
  const std::string d = make_temp_dir("plan-png");
  const auto r = run_cli({"plan", "random:64x64:0.2:7", "--from", "1,1", "--to", "60,60", "--json",
                          d + "/p.json", "--png", d + "/no-such-dir/p.png"});
  EXPECT_EQ(r.exit_code, kIoExit) << r.err;
  EXPECT_NE(r.err.find(d + "/no-such-dir/p.png"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("(ENOENT)"), std::string::npos) << r.err;
  EXPECT_TRUE(entries(d).empty()) << r.err;  // no p.json, no temporary file
}

// ---- item 7: a reused run directory ----------------------------------------------------------

TEST(RunDirectory, AnEarlierRunIsRefusedUnlessForceWhichClearsIt) {
  const std::string d = make_temp_dir("reuse");
  const std::string out = d + "/out";
  // A team run: maps, routes and merged points for three robots.
  ASSERT_EQ(
      run_cli({"run", "scenarios/team-map1.yaml", "--duration", "200", "--out", out, "--quiet"})
          .exit_code,
      0);
  const auto team = snapshot(out);
  ASSERT_TRUE(team.count("route_r2.csv") && team.count("map_team.yaml"));
  const std::string thesis = thesis_scenario(d, "section1");
  const auto refused = run_cli({"run", thesis, "--out", out, "--quiet"});
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find(out + ": the run directory holds an earlier run: --force replaces it"),
            std::string::npos)
      << refused.err;
  EXPECT_EQ(snapshot(out), team);
  // --force: exactly the files of a fresh run of the new scenario, byte for byte.
  ASSERT_EQ(run_cli({"run", thesis, "--out", out, "--quiet", "--force"}).exit_code, 0);
  const std::string fresh = d + "/fresh";
  ASSERT_EQ(run_cli({"run", thesis, "--out", fresh, "--quiet"}).exit_code, 0);
  EXPECT_EQ(entries(out), entries(fresh));
  EXPECT_FALSE(fs::exists(out + "/route_r0.csv"));
  EXPECT_FALSE(fs::exists(out + "/map_team.yaml"));
  expect_identical_runs(out, fresh, {"trajectory.csv", "events.jsonl", "scenario.resolved.yaml"});
}

TEST(RunDirectory, ANonEmptyDirectoryHoldingNoRunIsNeverTouched) {
  const std::string d = make_temp_dir("notarun");
  std::ofstream(d + "/thesis.tex") << "\\chapter{mine}\n";
  for (const bool force : {false, true}) {
    std::vector<std::string> args{
        "run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--duration", "5", "--out", d, "--quiet"};
    if (force) args.push_back("--force");
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.err.find("is not empty and holds no run"), std::string::npos) << r.err;
    EXPECT_EQ(entries(d), std::vector<std::string>{"thesis.tex"});
  }
  // An empty directory is used as it is.
  const std::string empty = make_temp_dir("emptyout");
  EXPECT_EQ(run_cli({"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--duration", "5", "--out",
                     empty, "--quiet"})
                .exit_code,
            0);
  EXPECT_TRUE(fs::exists(empty + "/metrics.json"));
}

// ---- item 27: kill -9 leaves whole lines -----------------------------------------------------

bool is_number(const std::string& s) {
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return !s.empty() && r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Every file of a (possibly killed) run directory is whole, or valid up to its last line. A line
// file may end torn only at a page boundary, core/line_file.hpp's one residual window (SIGKILL
// inside the kernel's page-by-page copy of a flush); those are counted into `page_tears` and the
// lines before the tear are checked.
void expect_whole_files(const std::string& dir, int& page_tears) {
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string name = e.path().filename().string();
    std::string text = slurp(e.path().string());
    SCOPED_TRACE(e.path().string());
    if (name.find(".tmp.") != std::string::npos) continue;  // an atomic write in progress
    const std::string ext = e.path().extension().string();
    if (ext == ".csv" || ext == ".jsonl") {
      if (text.empty()) continue;
      if (text.back() != '\n' && text.size() % 4096 == 0) {
        ++page_tears;
        text.erase(text.rfind('\n') + 1);
        if (text.empty()) continue;
      }
      ASSERT_EQ(text.back(), '\n')
          << "torn last line: ..."
          << text.substr(text.size() - std::min<std::size_t>(60, text.size()));
      const auto lines = lines_of(text);
      if (ext == ".jsonl") {
        for (const auto& l : lines) EXPECT_TRUE(nlohmann::json::accept(l)) << l;
        continue;
      }
      const std::size_t fields = csv_fields(lines[0]).size();
      for (const auto& l : lines) ASSERT_EQ(csv_fields(l).size(), fields) << l;
      if (name == "trajectory.csv")
        for (std::size_t i = 1; i < lines.size(); ++i) {
          const auto f = csv_fields(lines[i]);
          for (int k : {0, 2, 3, 4, 5, 6, 7}) ASSERT_TRUE(is_number(f[k])) << lines[i];
          for (int k : {8, 9}) ASSERT_TRUE(f[k].empty() || is_number(f[k])) << lines[i];
        }
    } else if (ext == ".json") {
      EXPECT_TRUE(nlohmann::json::accept(text));
    } else if (ext == ".yaml") {
      EXPECT_NO_THROW(YAML::Load(text));
      EXPECT_FALSE(text.empty());
    } else if (ext == ".png") {
      ASSERT_GE(text.size(), 20u);
      EXPECT_EQ(text.substr(1, 3), "PNG");
      EXPECT_EQ(text.substr(text.size() - 8, 4), "IEND");
    } else if (ext == ".pgm") {
      std::istringstream in(text);
      std::string magic;
      int w = 0, h = 0, maxval = 0;
      in >> magic >> w >> h >> maxval;
      ASSERT_EQ(magic, "P5");
      EXPECT_EQ(text.size() - static_cast<std::size_t>(in.tellg()) - 1,
                static_cast<std::size_t>(w) * h);
    } else if (ext == ".html") {
      EXPECT_NE(text.find("</html>"), std::string::npos);
    }
  }
}

// Starts `swarmmap ARGS` from the repository root, SIGKILLs it after `after`, and returns
// whether it was still running then (the kill ended it).
bool run_and_kill(const std::vector<std::string>& args, std::chrono::milliseconds after) {
  std::vector<std::string> argv_s{SWARMMAP_CLI};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const fs::path cwd = fs::current_path();
  fs::current_path(repo_root());
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, SWARMMAP_CLI, &fa, nullptr, argv.data(), environ);
  fs::current_path(cwd);
  posix_spawn_file_actions_destroy(&fa);
  EXPECT_EQ(rc, 0);
  std::this_thread::sleep_for(after);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

TEST(RunDirectory, KillNineLeavesOnlyWholeLinesAndWholeFiles) {
  // A 10-hour thesis run (several seconds of simulation): killed at four moments while it
  // writes trajectory.csv, events.jsonl and viewer.jsonl line by line.
  int killed_with_rows = 0, page_tears = 0;
  for (int ms : {300, 800, 1500, 2500}) {
    const std::string out = make_temp_dir("kill");
    const bool killed = run_and_kill({"run", "scenarios/thesis/p2-laser-s1-60min.yaml",
                                      "--duration", "36000", "--out", out, "--quiet"},
                                     std::chrono::milliseconds(ms));
    SCOPED_TRACE(ms);
    EXPECT_TRUE(killed);
    expect_whole_files(out, page_tears);
    if (killed && lines_of(slurp(out + "/trajectory.csv")).size() > 1) ++killed_with_rows;
  }
  EXPECT_GE(killed_with_rows, 1);  // the check above was not vacuous
  // A team run killed during its simulation and during its final writes.
  for (int ms : {400, 900}) {
    const std::string out = make_temp_dir("kill-team");
    (void)run_and_kill({"run", "scenarios/team-map1.yaml", "--out", out, "--quiet"},
                       std::chrono::milliseconds(ms));
    SCOPED_TRACE(ms);
    expect_whole_files(out, page_tears);
  }
  // stdio's fixed-size blocks would tear nearly every line file of every kill (18 files here);
  // the residual window is microseconds per flush.
  EXPECT_LE(page_tears, 1);
}

// ---- item 28: I/O failures -------------------------------------------------------------------

TEST(RunDirectory, AFullDiskIsExit74NamingTheFileAndRemovesTheRun) {
  // A file-size limit of 256 KiB (SIGXFSZ ignored, so writes fail with EFBIG, as a full disk
  // fails them with ENOSPC): trajectory.csv or viewer.jsonl outgrows it part-way.
  const std::string d = make_temp_dir("fsize");
  const auto r =
      run_cli_in(repo_root(),
                 {"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--out", d + "/out", "--quiet"},
                 "trap '' XFSZ; prlimit --fsize=262144 ");
  EXPECT_EQ(r.exit_code, kIoExit) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("swarmmap: I/O error: " + d + "/out/"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(": cannot write: File too large (EFBIG)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d + "/out"));  // a failed run writes nothing
  // Also the parents it made for --out.
  const auto deep = run_cli_in(
      repo_root(),
      {"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--out", d + "/a/b/out", "--quiet"},
      "trap '' XFSZ; prlimit --fsize=262144 ");
  EXPECT_EQ(deep.exit_code, kIoExit) << deep.err;
  EXPECT_TRUE(entries(d).empty());
}

TEST(RunDirectory, DevFullAndUnwritableDirectoriesAreExit74WithTheReason) {
  const std::vector<std::string> plan{"plan", "random:32x32:0.1:3", "--from", "1,1", "--to",
                                      "30,30"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = plan;
    a.insert(a.end(), extra.begin(), extra.end());
    return run_cli(a);
  };
  const auto full = with({"--json", "/dev/full"});
  EXPECT_EQ(full.exit_code, kIoExit) << full.err;
  EXPECT_NE(full.err.find("/dev/full: cannot write: No space left on device (ENOSPC)"),
            std::string::npos)
      << full.err;
  struct stat st {};
  ASSERT_EQ(::stat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));

  const std::string ro = unwritable_dir();
  const auto json = with({"--json", ro + "/swarmmap-test.json"});
  EXPECT_EQ(json.exit_code, kIoExit) << json.err;
  EXPECT_NE(json.err.find(ro + "/swarmmap-test.json: cannot create the temporary file"),
            std::string::npos)
      << json.err;
  EXPECT_TRUE(json.err.find("(EACCES)") != std::string::npos ||
              json.err.find("(EPERM)") != std::string::npos)
      << json.err;
  const auto run = run_cli({"run", "scenarios/thesis/p1-laser-s1-5min.yaml", "--duration", "5",
                            "--out", ro + "/swarmmap-test-run", "--quiet"});
  EXPECT_EQ(run.exit_code, kIoExit) << run.err;
  EXPECT_NE(run.err.find(ro + "/swarmmap-test-run: cannot create the run directory"),
            std::string::npos)
      << run.err;
  EXPECT_FALSE(fs::exists(ro + "/swarmmap-test-run"));
}

TEST(RunDirectory, AWriteFailingPartWayLeavesNoTemporaryFile) {
  // 8 KiB: the JSON fits, the PNG does not; the PNG's temporary file fails part-way.
  const std::string d = make_temp_dir("partway");
  const auto r = run_cli_in(repo_root(),
                            {"plan", "random:64x64:0.2:7", "--from", "1,1", "--to", "60,60",
                             "--json", d + "/p.json", "--png", d + "/p.png"},
                            "trap '' XFSZ; prlimit --fsize=8192 ");
  EXPECT_EQ(r.exit_code, kIoExit) << r.err;
  EXPECT_NE(r.err.find(d + "/p.png: cannot write: File too large (EFBIG)"), std::string::npos)
      << r.err;
  EXPECT_TRUE(entries(d).empty());
}

// ---- item 29: special files ------------------------------------------------------------------

TEST(RunDirectory, OutputsFollowSymlinksAndWriteFifosDevicesAndDashInPlace) {
  const std::vector<std::string> plan{
      "plan", "random:32x32:0.1:3", "--from", "1,1", "--to", "30,30", "--json"};
  auto with = [&](const std::string& json) {
    std::vector<std::string> a = plan;
    a.push_back(json);
    return run_cli(a);
  };
  const std::string d = make_temp_dir("special");
  ASSERT_EQ(with(d + "/plain.json").exit_code, 0);
  // The plan's JSON without its timings (the fields that differ from run to run).
  auto plan_json = [](const std::string& text) {
    if (!nlohmann::json::accept(text)) return nlohmann::json();
    nlohmann::json j = nlohmann::json::parse(text);
    j.erase("time_us");
    j.erase("setup_us");
    return j;
  };
  const nlohmann::json expected = plan_json(slurp(d + "/plain.json"));
  ASSERT_EQ(expected["status"], "exact");

  // A symbolic link: the link stays, its target gets the JSON.
  fs::create_directories(d + "/real");
  std::ofstream(d + "/real/target.json") << "old";
  fs::create_symlink("real/target.json", d + "/link.json");
  ASSERT_EQ(with(d + "/link.json").exit_code, 0);
  EXPECT_TRUE(fs::is_symlink(d + "/link.json"));
  EXPECT_EQ(plan_json(slurp(d + "/real/target.json")), expected);

  // A FIFO: written through, still a FIFO.
  const std::string fifo = d + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string got;
  std::thread reader([&] { got = slurp(fifo); });
  EXPECT_EQ(with(fifo).exit_code, 0);
  reader.join();
  EXPECT_EQ(plan_json(got), expected);
  struct stat st {};
  ASSERT_EQ(::lstat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));

  // A device: /dev/null stays a device.
  EXPECT_EQ(with("/dev/null").exit_code, 0);
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));

  // `-`: the JSON on stdout, after the summary; no file named "-".
  const auto dash = with("-");
  EXPECT_EQ(dash.exit_code, 0);
  const std::size_t brace = dash.out.find("\n{\n");
  ASSERT_NE(brace, std::string::npos) << dash.out;
  EXPECT_EQ(plan_json(dash.out.substr(brace + 1)), expected);
  EXPECT_EQ(dash.out.find("status exact\n"), 0u);
  EXPECT_FALSE(fs::exists(repo_root() + "/-"));
  // Nothing else was left in the directory (no temporary files).
  EXPECT_EQ(entries(d), (std::vector<std::string>{"link.json", "pipe", "plain.json", "real",
                                                  "real/target.json"}));
}

}  // namespace
}  // namespace swarmmap::test
