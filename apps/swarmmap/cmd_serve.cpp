// `swarmmap serve RUN_DIR [--port P] [--bind ADDR] [--autoplay]`: replays a finished run
// directory to the browser page and to Foxglove over the Foxglove WebSocket protocol
// (docs/viewer.md). Prints the address on stdout once listening; stops on Ctrl-C.
#include <fmt/format.h>

#include <boost/asio/ip/address.hpp>
#include <cstdio>
#include <memory>

#include "cli_checks.hpp"
#include "command_registry.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "viewer/run_topics.hpp"
#include "viewer/server.hpp"

namespace swarmmap::cli {
namespace {

struct ServeArgs {
  std::string run_dir;
  int port = 8765;
  std::string bind = "127.0.0.1";
  std::string web;
  bool autoplay = false;
};

int serve_command(const ServeArgs& a) {
  boost::system::error_code ec;
  const auto addr = boost::asio::ip::make_address(a.bind, ec);
  if (ec) throw Error(fmt::format("--bind: '{}' is not an IP address", a.bind));
  if (!addr.is_loopback())
    std::fprintf(stderr,
                 "swarmmap serve: WARNING: listening on %s, not loopback: anyone who can reach "
                 "this address can watch the run and read the run directory\n",
                 a.bind.c_str());
  std::string web = a.web;
  if (web.empty()) {
    const auto found = find_data_path("web/dist/index.html");
    if (!found) throw Error("the viewer page web/dist is not built: run `make` (npm ci + build)");
    web = std::filesystem::path(*found).parent_path().string();
  }
  const viewer::RunTopics topics = viewer::RunTopics::load(a.run_dir);
  for (const auto& w : topics.warnings()) std::fprintf(stderr, "swarmmap serve: %s\n", w.c_str());
  viewer::ServerOptions opt;
  opt.bind = a.bind;
  opt.port = a.port;
  opt.web_root = web;
  opt.run_dir = a.run_dir;
  opt.autoplay = a.autoplay;
  opt.on_listening = [&](int port) {
    const std::string host = addr.is_v6() ? "[" + a.bind + "]" : a.bind;
    fmt::print("swarmmap serve: {} ({} robots, {:.1f} s) at http://{}:{}/ (Foxglove: ws://{}:{})\n",
               topics.name(), topics.robots().size(), topics.end_ns() * 1e-9, host, port, host,
               port);
    std::fflush(stdout);
  };
  return viewer::serve(topics, opt);
}

const CommandRegistration reg{
    {"serve", "Replay a run directory in the browser and to Foxglove (WebSocket)", 15,
     [](CLI::App& app) -> CommandRunner {
       auto args = std::make_shared<ServeArgs>();
       app.add_option("run_dir", args->run_dir, "run directory written by `swarmmap run`")
           ->required();
       app.add_option("--port", args->port, "TCP port (0 = any free port; default 8765)")
           ->check(integer_in(0, 65535));
       app.add_option("--bind", args->bind,
                      "address to listen on (default 127.0.0.1; anything else prints a warning)");
       app.add_option("--web", args->web,
                      "folder of the built page (default: web/dist found "
                      "next to the binary or the current directory)");
       app.add_flag("--autoplay", args->autoplay, "new clients start playing at 1x");
       return [args] { return serve_command(*args); };
     }}};

}  // namespace
}  // namespace swarmmap::cli
