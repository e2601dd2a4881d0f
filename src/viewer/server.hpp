// The viewer server: one port, HTTP for the page and the run directory, WebSocket with the
// subprotocol foxglove.websocket.v1 for the topics (docs/viewer.md). Built on Boost.Beast, one
// thread, asynchronous. Read-only: GET and HEAD only, files under the page folder or under
// /run/ from the run directory (viewer/static_files.hpp decides), never a listing.
//
// Live (serve_live): the same, over topics that grow as the run hands its frames over; a
// client follows the newest time unless it pauses or seeks back. A client that has not read
// what it was sent skips ticks (drops frames) instead of queueing more.
//
// Replay: each WebSocket client has its own playback clock (play, pause, seek, speed) driven by
// `playbackControl` JSON messages (swarmmap's documented equivalent of playback control); the
// server sends `time` binary messages (capability "time") and, per subscription, the messages
// whose time the clock has passed. A client starts paused at the run's start unless the server
// was told to autoplay.
//
// Bounds: at most max_clients WebSocket clients (the next gets HTTP 503), a client message at
// most max_message_bytes (larger closes that connection with 1009), at most max_queued_messages
// or max_queued_bytes waiting to be written to one client (beyond, the client is dropped: a
// stuck client never grows memory). A malformed frame or protocol message closes only the
// connection that sent it.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "viewer/live_feed.hpp"
#include "viewer/run_topics.hpp"

namespace swarmmap::viewer {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8765;       ///< 0 = any free port (the chosen one is reported by on_listening)
  std::string web_root;  ///< the built page (web/dist)
  std::string run_dir;   ///< served read-only under /run/
  int max_clients = 16;
  std::size_t max_message_bytes = 64 * 1024;
  std::size_t max_queued_messages = 4096;
  std::size_t max_queued_bytes = 32u << 20;
  double tick_s = 1.0 / 60;  ///< how often playing clocks advance and messages go out
  bool autoplay = false;     ///< new clients start playing at 1x (for Foxglove)
  /// Called once the port is open, with the port.
  std::function<void(int)> on_listening;
  /// Live: called once the finished run is being served as a replay.
  std::function<void()> on_replay;
  /// One line per notable thing (a client dropped, a bad request); stderr when empty.
  std::function<void(const std::string&)> log;
};

/// Serves `topics` until SIGINT or SIGTERM; returns 0. Error when the address cannot be bound.
int serve(const RunTopics& topics, const ServerOptions& options);

/// Live mode: serves `topics` (RunTopics::live) as `feed` fills them, clients following the
/// newest time; once the run has ended (feed.finish(true)), loads options.run_dir and serves it
/// as a replay (every client gets `unadvertise` of the live channels and `advertise` of the
/// replay's, with new ids). Until SIGINT or SIGTERM, or a failed run (feed.finish(false)).
int serve_live(RunTopics& topics, LiveFeed& feed, const ServerOptions& options);

}  // namespace swarmmap::viewer
