// `swarmmap run SCENARIO [--out DIR] [--force] [--seed N] [--duration S] [--set KEY=VALUE ...]`:
// runs one scenario (docs/scenarios.md) and writes its run directory (src/runner/run.hpp);
// prints a short summary and the directory on stdout. An --out holding an earlier run is
// refused unless --force (runner/run_writer.hpp).
//
// `--serve [--port P] [--bind ADDR] [--pace X|max] [--web DIR]` serves the run live while it
// goes (docs/viewer.md): the simulation runs on its own thread, paced to X times real time
// (default 1; `max`: as fast as it can), and hands the viewer its frames through a bounded queue
// that never blocks it (viewer/live_feed.hpp), so the run directory is what it is without
// --serve. Once the run has ended, the finished run is served as a replay until Ctrl-C. Ctrl-C
// during the run stops serving and pacing; the run then finishes at full speed, so its
// directory is complete.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <atomic>
#include <boost/asio/ip/address.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <thread>

#include <sys/resource.h>

#include "agent/mission.hpp"
#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/io_error.hpp"
#include "core/text.hpp"
#include "progress.hpp"
#include "runner/run.hpp"
#include "runner/run_writer.hpp"
#include "runner/scenario.hpp"
#include "viewer/live_feed.hpp"
#include "viewer/run_topics.hpp"
#include "viewer/server.hpp"

namespace swarmmap::cli {
namespace {

struct RunArgs {
  std::string scenario;
  std::string out;
  long long seed = -1;
  double duration_s = -1;
  std::vector<std::string> sets;
  bool quiet = false;
  bool force = false;
  bool serve = false;
  int port = 8765;
  std::string bind = "127.0.0.1";
  std::string pace = "1";
  std::string web;
};

void print_summary(const runner::Scenario& s, const runner::RunResult& r, const std::string& out);

// --serve: the run on its own thread, the server on this one (docs/viewer.md, "Live").
int serve_run(const RunArgs& a, const runner::Scenario& s, runner::RunOptions opt) {
  boost::system::error_code ec;
  const auto addr = boost::asio::ip::make_address(a.bind, ec);
  if (ec) throw Error(fmt::format("--bind: '{}' is not an IP address", a.bind));
  double pace = 0.0;
  if (a.pace != "max") {
    try {
      std::size_t used = 0;
      pace = std::stod(a.pace, &used);
      if (used != a.pace.size() || !(pace > 0)) throw std::invalid_argument("pace");
    } catch (const std::exception&) {
      throw Error(fmt::format("--pace: '{}' is neither a positive number nor max", a.pace));
    }
  }
  std::string web = a.web;
  if (web.empty()) {
    const auto found = find_data_path("web/dist/index.html");
    if (!found) throw Error("the viewer page web/dist is not built: run `make` (npm ci + build)");
    web = std::filesystem::path(*found).parent_path().string();
  }
  if (!addr.is_loopback())
    std::fprintf(stderr,
                 "swarmmap run: WARNING: listening on %s, not loopback: anyone who can reach "
                 "this address can watch the run and read the run directory\n",
                 a.bind.c_str());

  // The topics, known before the run starts.
  viewer::LiveSetup setup;
  setup.name = s.name;
  for (const auto& rb : s.robots) {
    setup.robots.push_back(rb.name);
    setup.frontiers.push_back(s.behaviour.explorer.kind == "frontier");
    setup.grids.push_back(s.behaviour.mapping.kind == "occupancy_grid");
  }
  if (!s.robots.empty()) setup.robot_radius_m = s.robots[0].loaded.description.body_radius_m;
  try {
    setup.world = viewer::world_grid(s.world, s.outputs.map_cell_m, s.world_load);
  } catch (const Error& e) {
    std::fprintf(stderr, "swarmmap run: no ground-truth map for the viewer: %s\n", e.what());
  }
  setup.team = agent::Mission(s.behaviour.mission).has(agent::MissionPhase::Share);
  setup.topology = s.robots.size() + (setup.team ? 1 : 0) > 1;
  viewer::RunTopics topics = viewer::RunTopics::live(setup);

  viewer::LiveFeed feed;
  std::atomic<bool> unpace{false};
  opt.pace = pace;
  opt.unpace = &unpace;
  opt.live = [&feed](runner::ViewerFrame&& f) { return feed.offer(f.t_s, std::move(f.lines)); };
  // The server needs the run directory to exist as it starts, while the run validates the
  // scenario on its own thread: a directory made here for a run that then fails is removed
  // again (run_scenario has removed what it wrote).
  runner::RunWriter::check_out_dir(opt.out_dir, opt.replace_run);
  bool made_dir = false;
  if (!std::filesystem::exists(opt.out_dir)) {
    std::error_code ec;
    std::filesystem::create_directories(opt.out_dir, ec);
    if (ec) throw IoError(opt.out_dir, "cannot create the run directory", ec.value());
    made_dir = true;
  }
  auto remove_made_dir = [&] {
    std::error_code ec;
    if (made_dir) std::filesystem::remove(opt.out_dir, ec);  // only when empty
  };

  runner::RunResult result;
  std::exception_ptr failure;
  double sim_cpu_s = 0.0;  // the simulation thread's CPU time (user + system): what live
                           // viewing costs the run is measured on it (docs/viewer.md)
  auto thread_cpu_s = [] {
    rusage u{};
    getrusage(RUSAGE_THREAD, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  };
  std::thread sim([&] {
    try {
      result = runner::run_scenario(s, opt);
      sim_cpu_s = thread_cpu_s();
      feed.finish(true);
    } catch (...) {
      failure = std::current_exception();
      feed.finish(false);
    }
  });
  viewer::ServerOptions so;
  so.bind = a.bind;
  so.port = a.port;
  so.web_root = web;
  so.run_dir = opt.out_dir;
  so.on_listening = [&](int port) {
    const std::string host = addr.is_v6() ? "[" + a.bind + "]" : a.bind;
    fmt::print("swarmmap run: {} live ({}) at http://{}:{}/ (Foxglove: ws://{}:{})\n", s.name,
               pace > 0 ? fmt::format("{}x", pace) : std::string("max pace"), host, port, host,
               port);
    std::fflush(stdout);
  };
  bool summarised = false;
  so.on_replay = [&] {  // the run has returned: `result` is set (feed.finish came after it)
    if (progress_wanted(a.quiet)) std::fprintf(stderr, "\r100.0 %%\n");
    print_summary(s, result, opt.out_dir);
    std::fflush(stdout);
    summarised = true;
    std::fprintf(stderr,
                 "swarmmap run: the run has ended; serving it as a replay (Ctrl-C stops)\n");
  };
  try {
    viewer::serve_live(topics, feed, so);
  } catch (...) {
    unpace = true;
    sim.join();
    if (failure) remove_made_dir();
    throw;
  }
  if (!feed.finished())
    std::fprintf(stderr, "\nswarmmap run: stopped serving; finishing the run at full speed\n");
  unpace = true;
  sim.join();
  if (failure) {
    remove_made_dir();
    std::rethrow_exception(failure);
  }
  std::fprintf(stderr,
               "swarmmap run: simulation thread CPU %.3f s, server thread CPU %.3f s; %lld live "
               "frames, %lld dropped\n",
               sim_cpu_s, thread_cpu_s(), static_cast<long long>(feed.offered()),
               static_cast<long long>(feed.dropped()));
  if (!summarised) {
    if (progress_wanted(a.quiet)) std::fprintf(stderr, "\r100.0 %%\n");
    print_summary(s, result, opt.out_dir);
  }
  return 0;
}

int run_command(const RunArgs& a) {
  std::vector<std::string> overrides = a.sets, flags;  // flags: which option gave each value
  for (const auto& set : a.sets) flags.push_back("--set " + escape_text(set));
  if (a.seed >= 0) {
    overrides.push_back(fmt::format("seed={}", a.seed));
    flags.push_back(fmt::format("--seed {}", a.seed));
  }
  if (a.duration_s >= 0) {
    overrides.push_back(fmt::format("duration_s={}", a.duration_s));
    flags.push_back(fmt::format("--duration {}", a.duration_s));
  }
  const runner::Scenario s = runner::load_scenario(a.scenario, overrides, flags);
  const std::string out = a.out.empty() ? (std::filesystem::path("runs") / s.name).string() : a.out;
  runner::RunOptions opt;
  opt.out_dir = out;
  opt.replace_run = a.force;
  // Percentages redrawn in place only on a terminal: a log gets none (cli/progress.hpp).
  if (progress_wanted(a.quiet))
    opt.progress = [](double f) { std::fprintf(stderr, "\r%5.1f %%", 100.0 * f); };
  if (a.serve) return serve_run(a, s, opt);
  const runner::RunResult r = runner::run_scenario(s, opt);
  if (progress_wanted(a.quiet)) std::fprintf(stderr, "\r100.0 %%\n");
  print_summary(s, r, out);
  return 0;
}

void print_summary(const runner::Scenario& s, const runner::RunResult& r, const std::string& out) {
  const auto& m = r.metrics;
  // The wall-clock split stays inside the one line check_identical.sh drops.
  fmt::print(
      "{}: {:.0f} s simulated in {:.2f} s (setup {:.2f} s, steps {:.2f} s, outputs {:.2f} s; "
      "{:.0f}x real time)\n",
      s.name, m.sim_time_s, m.wall_time_s, r.setup_wall_s, r.simulation_wall_s, r.outputs_wall_s,
      m.real_time_factor);
  for (const auto& rb : m.robots) {
    std::vector<std::string> list;
    for (const auto& e : rb.sections_entered) list.push_back(e.section);
    const std::string secs = fmt::format("{}", fmt::join(list, " "));
    fmt::print(
        "  {}: {:.2f} m, {} nodes, {} collisions, sections [{}], thesis error max {:.3f} %, "
        "position error max {:.3f} m, ATE {:.3f} m\n",
        rb.name, rb.distance_m, rb.nodes, rb.collisions, secs, rb.thesis_error_pct_max,
        rb.position_error_m_max, rb.ate_rmse_m);
    if (const auto& nav = rb.navigation) {
      if (nav->goal_reached)
        fmt::print(
            "      goal reached in {:.1f} s: route {:.2f} m, driven {:.2f} m, tracking RMSE "
            "{:.3f} m, {} replans, {} collisions following\n",
            nav->time_to_goal_s.value_or(0.0), nav->route_length_m, nav->driven_length_m,
            nav->tracking_rmse_m, nav->replans, nav->collisions_following);
      else
        fmt::print("      goal NOT reached: {} ({:.2f} m from its centre, {} replans)\n",
                   nav->end_reason, nav->final_goal_distance_m, nav->replans);
    }
  }
  fmt::print("{}\n", out);
}

const CommandRegistration reg{
    {"run", "Run a scenario and write its run directory", 10, [](CLI::App& app) -> CommandRunner {
       auto args = std::make_shared<RunArgs>();
       app.add_option("scenario", args->scenario, "scenario YAML file")->required();
       app.add_option("--out", args->out, "run directory (default runs/NAME)");
       app.add_option("--seed", args->seed, "run seed (overrides the scenario's)")
           ->check(integer_in(0, std::numeric_limits<long long>::max()));
       app.add_option("--duration", args->duration_s, "simulated duration in s")
           ->check(number_in(0, std::numeric_limits<double>::infinity()));
       app.add_option("--set", args->sets, "override a scenario key: KEY=VALUE (repeatable)");
       app.add_flag("--quiet", args->quiet, "no progress on stderr");
       app.add_flag("--force", args->force,
                    "replace the earlier run in --out (cleared once the scenario is valid); "
                    "without it a run directory holding a run is refused");
       CLI::Option* serve =
           app.add_flag("--serve", args->serve,
                        "serve the run live to the browser page and Foxglove (docs/viewer.md)");
       app.add_option("--port", args->port, "--serve: TCP port (0 = any free port; default 8765)")
           ->check(integer_in(0, 65535))
           ->needs(serve);
       app.add_option("--bind", args->bind,
                      "--serve: address to listen on (default 127.0.0.1; anything else warns)")
           ->needs(serve);
       app.add_option("--pace", args->pace,
                      "--serve: simulated seconds per second (default 1), or max")
           ->needs(serve);
       app.add_option("--web", args->web, "--serve: folder of the built page (default web/dist)")
           ->needs(serve);
       return [args] { return run_command(*args); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
