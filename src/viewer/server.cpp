#include "viewer/server.hpp"

#include <fmt/format.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "core/error.hpp"
#include "viewer/foxglove_schemas.hpp"
#include "viewer/static_files.hpp"

namespace swarmmap::viewer {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
namespace fs = std::filesystem;
using tcp = net::ip::tcp;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

namespace {

constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr int kMaxHttpConnections = 64;
constexpr std::size_t kMaxSubscriptions = 1024;
constexpr std::size_t kLogBacklog = 50;  // every-message channels: sent on subscribe and seek
// A client with more than this waiting to be written skips ticks (drops frames).
constexpr std::size_t kBusyMessages = 256;
constexpr std::size_t kBusyBytes = 4u << 20;
constexpr std::chrono::seconds kStuck{30};

class WsSession;

struct Shared {
  const RunTopics* topics;  // the live run's (growing), then the finished run's
  const ServerOptions& opt;
  fs::path web_root;  // canonical
  fs::path run_root;  // canonical
  std::string server_info;
  std::string advertise;
  std::vector<std::weak_ptr<WsSession>> sessions;
  int ws_clients = 0;
  int http_connections = 0;
  std::uint64_t next_client = 1;
  int id_base = 0;            // channel ids on the wire are id_base + the topics' ids
  bool live_running = false;  // a live run is still going

  const Channel* channel(std::int64_t wire_id) const {
    const std::int64_t i = wire_id - id_base;
    if (i < 1 || i > static_cast<std::int64_t>(topics->channels().size())) return nullptr;
    return &topics->channels()[static_cast<std::size_t>(i - 1)];
  }

  void log(const std::string& s) const {
    if (opt.log)
      opt.log(s);
    else
      std::fprintf(stderr, "swarmmap serve: %s\n", s.c_str());
  }
};

// Little-endian, as the protocol's binary messages are.
void put_u32(std::string& s, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}
void put_u64(std::string& s, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
}

bool offers_subprotocol(beast::string_view header) {
  // A comma-separated list of tokens.
  std::size_t start = 0;
  while (start <= header.size()) {
    std::size_t comma = header.find(',', start);
    if (comma == beast::string_view::npos) comma = header.size();
    beast::string_view tok = header.substr(start, comma - start);
    while (!tok.empty() && (tok.front() == ' ' || tok.front() == '\t')) tok.remove_prefix(1);
    while (!tok.empty() && (tok.back() == ' ' || tok.back() == '\t')) tok.remove_suffix(1);
    if (tok == kSubprotocol) return true;
    start = comma + 1;
  }
  return false;
}

class WsSession : public std::enable_shared_from_this<WsSession> {
 public:
  WsSession(tcp::socket&& socket, Shared& sh)
      : ws_(std::move(socket)), sh_(sh), id_(sh.next_client++) {
    ++sh_.ws_clients;
    playing_ = sh_.opt.autoplay || sh_.live_running;
    follow_ = sh_.live_running;  // a live client starts at the live edge
  }
  ~WsSession() { --sh_.ws_clients; }
  WsSession(const WsSession&) = delete;
  WsSession& operator=(const WsSession&) = delete;

  void run(http::request<http::empty_body> req) {
    beast::get_lowest_layer(ws_).expires_never();
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(sh_.opt.max_message_bytes);
    ws_.set_option(websocket::stream_base::decorator([](websocket::response_type& res) {
      res.set(http::field::sec_websocket_protocol, kSubprotocol);
      res.set(http::field::server, "swarmmap");
    }));
    ws_.async_accept(req, beast::bind_front_handler(&WsSession::on_accept, shared_from_this()));
  }

  // Advances this client's clock and sends what it passed. Live: a client that follows stays at
  // the newest time received; one that plays and reaches it follows from then on.
  void tick(Clock::time_point now) {
    if (dead_ || !open_) return;
    const auto end = static_cast<double>(sh_.topics->end_ns());
    if (playing_) {
      if (follow_) {
        t_ns_ = end;
      } else {
        t_ns_ += speed_ * std::chrono::duration<double, std::nano>(now - last_tick_).count();
      }
      if (t_ns_ >= end) {
        t_ns_ = end;
        if (sh_.live_running) {
          if (!follow_) {
            follow_ = true;
            send_playback_state(false, "");
          }
        } else {
          playing_ = false;
          follow_ = false;
          send_playback_state(false, "");
        }
      }
    }
    last_tick_ = now;
    const auto cur = static_cast<std::int64_t>(std::llround(t_ns_));
    if (cur == sent_until_ns_) return;
    // A client that has not read what it was sent skips this tick: it gets the state of a
    // later one (every event still, as nothing is marked sent), so a slow viewer drops frames
    // rather than piling them up.
    if (queue_.size() > kBusyMessages || queued_bytes_ > kBusyBytes) {
      // ... but one that reads nothing at all for kStuck is dropped.
      if (writing_ && now - last_write_done_ > kStuck)
        drop(fmt::format("nothing read for {} s: dropped", kStuck.count()));
      return;
    }
    send_time(cur);
    for (auto& [sub, s] : subs_) {
      const int ch = s.channel;
      const Channel& c = sh_.topics->channels()[ch - 1];
      if (c.kind != ChannelKind::Timed) {
        if (auto m = sh_.topics->state_at(ch, cur)) send_data(sub, cur, *m);
        continue;
      }
      const auto msgs = sh_.topics->between(ch, s.until_ns, cur);  // empty going back
      s.until_ns = cur;
      if (c.every_message) {
        for (const TimedMessage* m : msgs) send_data(sub, m->t_ns, *m->json);
      } else if (!msgs.empty()) {
        send_data(sub, msgs.back()->t_ns, *msgs.back()->json);
      }
    }
    sent_until_ns_ = cur;
  }

  bool dead() const { return dead_; }

  // The live run ended: its channels go, the finished run's come (new ids); the client, which
  // resubscribes on advertise, is then served the replay, paused where it was.
  void switch_to_replay(const std::vector<int>& old_wire_ids) {
    if (dead_ || !open_) return;
    enqueue(std::make_shared<const std::string>(
                json{{"op", "unadvertise"}, {"channelIds", old_wire_ids}}.dump()),
            false);
    subs_.clear();
    enqueue(std::make_shared<const std::string>(sh_.advertise), false);
    t_ns_ = std::min(t_ns_, static_cast<double>(sh_.topics->end_ns()));
    playing_ = false;
    follow_ = false;
    sent_until_ns_ = -1;
    send_playback_state(false, "");
  }

 private:
  struct Out {
    std::shared_ptr<const std::string> data;
    bool binary = false;
  };
  struct Subscription {
    int channel = 0;
    std::int64_t until_ns = -1;  ///< timed messages up to this time have been sent
  };

  void on_accept(beast::error_code ec) {
    if (ec) return;
    open_ = true;
    last_tick_ = Clock::now();
    enqueue(std::make_shared<const std::string>(sh_.server_info), false);
    enqueue(std::make_shared<const std::string>(sh_.advertise), false);
    do_read();
  }

  void do_read() {
    ws_.async_read(buf_, beast::bind_front_handler(&WsSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      // Beast has already failed the connection with the right close code (1009 for a message
      // over read_message_max, 1002 for a protocol error); nothing else is affected.
      if (ec != websocket::error::closed && ec != net::error::operation_aborted && !dead_)
        sh_.log(fmt::format("client {}: closed: {}", id_, ec.message()));
      dead_ = true;
      return;
    }
    if (!ws_.got_text()) {
      close_with(websocket::close_code::unknown_data, "binary client messages are not supported");
      return;
    }
    const std::string text = beast::buffers_to_string(buf_.data());
    buf_.consume(buf_.size());
    const json msg = json::parse(text, nullptr, false);
    if (msg.is_discarded() || !msg.is_object() || !msg.contains("op") || !msg["op"].is_string()) {
      close_with(websocket::close_code::policy_error, "not a JSON object with a string op");
      return;
    }
    if (!handle(msg)) return;
    do_read();
  }

  // False when the message was malformed and the connection is being closed.
  bool handle(const json& msg) {
    const std::string op = msg["op"].get<std::string>();
    if (op == "subscribe") {
      if (!msg.contains("subscriptions") || !msg["subscriptions"].is_array())
        return close_with(websocket::close_code::policy_error, "subscribe needs subscriptions");
      for (const json& s : msg["subscriptions"]) {
        if (!s.is_object() || !s.contains("id") || !s["id"].is_number_unsigned() ||
            !s.contains("channelId") || !s["channelId"].is_number_integer() ||
            s["id"].get<std::uint64_t>() > 0xffffffffu)
          return close_with(websocket::close_code::policy_error,
                            "a subscription needs an unsigned 32-bit id and a channelId");
        const auto sub = s["id"].get<std::uint32_t>();
        const auto wire = s["channelId"].get<std::int64_t>();
        const Channel* chan = sh_.channel(wire);
        if (!chan) {
          send_status(2, fmt::format("no channel {}", wire));
          continue;
        }
        const int ch = chan->id;
        if (subs_.count(sub)) {
          send_status(2, fmt::format("subscription id {} is in use", sub));
          continue;
        }
        if (subs_.size() >= kMaxSubscriptions) {
          send_status(2, "too many subscriptions");
          continue;
        }
        subs_[sub] = {ch, -1};
        send_current(sub, subs_[sub]);
      }
      return true;
    }
    if (op == "unsubscribe") {
      if (!msg.contains("subscriptionIds") || !msg["subscriptionIds"].is_array())
        return close_with(websocket::close_code::policy_error, "unsubscribe needs subscriptionIds");
      for (const json& id : msg["subscriptionIds"]) {
        if (!id.is_number_unsigned())
          return close_with(websocket::close_code::policy_error,
                            "subscription ids are unsigned integers");
        subs_.erase(static_cast<std::uint32_t>(id.get<std::uint64_t>()));
      }
      return true;
    }
    if (op == "playbackControl") return playback_control(msg);
    send_status(1, fmt::format("unsupported op '{}'", op));
    return true;
  }

  bool playback_control(const json& msg) {
    std::string request_id;
    if (msg.contains("requestId")) {
      if (!msg["requestId"].is_string() || msg["requestId"].get<std::string>().size() > 256)
        return close_with(websocket::close_code::policy_error, "requestId is a short string");
      request_id = msg["requestId"].get<std::string>();
    }
    if (msg.contains("speed")) {
      if (!msg["speed"].is_number())
        return close_with(websocket::close_code::policy_error, "speed is a number");
      const double s = msg["speed"].get<double>();
      if (!(s > 0 && s <= 100000)) {
        send_status(2, "speed must be in (0, 100000]");
      } else {
        speed_ = s;
      }
    }
    bool seeked = false;
    if (msg.contains("seekTime")) {
      if (!msg["seekTime"].is_number())
        return close_with(websocket::close_code::policy_error, "seekTime is a number (ns)");
      const double t = msg["seekTime"].get<double>();
      t_ns_ = std::clamp(t, 0.0, static_cast<double>(sh_.topics->end_ns()));
      seeked = true;
      follow_ = false;
    }
    if (msg.contains("playing")) {
      if (!msg["playing"].is_boolean())
        return close_with(websocket::close_code::policy_error, "playing is a boolean");
      playing_ = msg["playing"].get<bool>();
      if (!playing_) follow_ = false;
      if (playing_ && !sh_.live_running && t_ns_ >= static_cast<double>(sh_.topics->end_ns()))
        t_ns_ = 0;  // restart
    }
    if (msg.contains("live")) {
      // Back to the live edge (while the run goes on; afterwards it is the end of the replay).
      if (!msg["live"].is_boolean())
        return close_with(websocket::close_code::policy_error, "live is a boolean");
      if (msg["live"].get<bool>()) {
        playing_ = sh_.live_running;
        follow_ = sh_.live_running;
        t_ns_ = static_cast<double>(sh_.topics->end_ns());
        seeked = true;
      }
    }
    last_tick_ = Clock::now();
    if (seeked) {
      const auto cur = static_cast<std::int64_t>(std::llround(t_ns_));
      send_time(cur);
      for (auto& [sub, s] : subs_) send_current(sub, s);
      sent_until_ns_ = cur;
    }
    send_playback_state(seeked, request_id);
    return true;
  }

  // What a new subscription (or one after a seek) needs: the state at the clock's time, or the
  // last few messages of an every-message channel.
  void send_current(std::uint32_t sub, Subscription& s) {
    const int ch = s.channel;
    const Channel& c = sh_.topics->channels()[ch - 1];
    const auto cur = static_cast<std::int64_t>(std::llround(t_ns_));
    s.until_ns = cur;
    if (c.every_message) {
      const auto msgs = sh_.topics->between(ch, -1, cur);
      // Live, before the run's first frame: its messages at t = 0 are still to come, and the
      // next tick's (until, cur] would skip them.
      if (msgs.empty() && sh_.live_running) s.until_ns = -1;
      const std::size_t from = msgs.size() > kLogBacklog ? msgs.size() - kLogBacklog : 0;
      for (std::size_t i = from; i < msgs.size(); ++i)
        send_data(sub, msgs[i]->t_ns, *msgs[i]->json);
    } else if (auto m = sh_.topics->state_at(ch, cur)) {
      send_data(sub, c.kind == ChannelKind::Timed ? -1 : cur, *m);
    }
  }

  void send_data(std::uint32_t sub, std::int64_t t_ns, const std::string& payload) {
    auto frame = std::make_shared<std::string>();
    frame->reserve(13 + payload.size());
    *frame += static_cast<char>(0x01);
    put_u32(*frame, sub);
    put_u64(*frame, static_cast<std::uint64_t>(std::max<std::int64_t>(
                        t_ns < 0 ? static_cast<std::int64_t>(std::llround(t_ns_)) : t_ns, 0)));
    *frame += payload;
    enqueue(std::move(frame), true);
  }

  void send_time(std::int64_t t_ns) {
    auto frame = std::make_shared<std::string>();
    *frame += static_cast<char>(0x02);
    put_u64(*frame, static_cast<std::uint64_t>(t_ns));
    enqueue(std::move(frame), true);
  }

  void send_status(int level, const std::string& message) {
    enqueue(std::make_shared<const std::string>(
                json{{"op", "status"}, {"level", level}, {"message", message}}.dump()),
            false);
  }

  void send_playback_state(bool did_seek, const std::string& request_id) {
    json s{{"op", "playbackState"},
           {"playing", playing_},
           {"speed", speed_},
           {"currentTime", static_cast<std::int64_t>(std::llround(t_ns_))},
           {"startTime", sh_.topics->start_ns()},
           {"endTime", sh_.topics->end_ns()},
           {"didSeek", did_seek},
           {"ended", !sh_.live_running && t_ns_ >= static_cast<double>(sh_.topics->end_ns())},
           {"live", sh_.live_running},
           {"following", follow_}};
    if (!request_id.empty()) s["requestId"] = request_id;
    enqueue(std::make_shared<const std::string>(s.dump()), false);
  }

  void enqueue(std::shared_ptr<const std::string> data, bool binary) {
    if (dead_) return;
    if (queue_.size() >= sh_.opt.max_queued_messages ||
        queued_bytes_ + data->size() > sh_.opt.max_queued_bytes) {
      drop(fmt::format("{} messages ({} bytes) waiting: dropped", queue_.size(), queued_bytes_));
      return;
    }
    queued_bytes_ += data->size();
    queue_.push_back({std::move(data), binary});
    if (!writing_) do_write();
  }

  void do_write() {
    if (!writing_) last_write_done_ = Clock::now();  // the wait starts now
    writing_ = true;
    ws_.binary(queue_.front().binary);
    ws_.async_write(net::buffer(*queue_.front().data),
                    beast::bind_front_handler(&WsSession::on_write, shared_from_this()));
  }

  void on_write(beast::error_code ec, std::size_t) {
    writing_ = false;
    last_write_done_ = Clock::now();
    if (ec || dead_) {
      dead_ = true;
      return;
    }
    queued_bytes_ -= queue_.front().data->size();
    queue_.pop_front();
    if (!queue_.empty()) do_write();
  }

  // A stuck or misbehaving client: its socket is closed at once (no close handshake, since it
  // would wait behind the stuck queue); pending operations then end and free the session.
  void drop(const std::string& why) {
    if (dead_) return;
    dead_ = true;
    sh_.log(fmt::format("client {}: {}", id_, why));
    beast::error_code ec;
    beast::get_lowest_layer(ws_).socket().shutdown(tcp::socket::shutdown_both, ec);
    beast::get_lowest_layer(ws_).socket().close(ec);
    queue_.clear();
    queued_bytes_ = 0;
  }

  bool close_with(websocket::close_code code, const std::string& why) {
    sh_.log(fmt::format("client {}: closing ({}): {}", id_, static_cast<int>(code), why));
    if (writing_) {
      drop(why);  // a close frame cannot overtake a write in progress
      return false;
    }
    dead_ = true;
    ws_.async_close(websocket::close_reason(code, why),
                    [self = shared_from_this()](beast::error_code) {});
    return false;
  }

  websocket::stream<beast::tcp_stream> ws_;
  Shared& sh_;
  std::uint64_t id_;
  beast::flat_buffer buf_;
  std::deque<Out> queue_;
  std::size_t queued_bytes_ = 0;
  bool writing_ = false;
  bool open_ = false;
  bool dead_ = false;
  std::map<std::uint32_t, Subscription> subs_;  // by subscription id
  double t_ns_ = 0;
  bool playing_ = false;
  bool follow_ = false;  ///< live: the clock stays at the newest time received
  Clock::time_point last_write_done_ = Clock::now();
  double speed_ = 1.0;
  Clock::time_point last_tick_;
  std::int64_t sent_until_ns_ = -1;
};

class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket&& socket, Shared& sh) : stream_(std::move(socket)), sh_(sh) {
    ++sh_.http_connections;
  }
  ~HttpSession() { --sh_.http_connections; }
  HttpSession(const HttpSession&) = delete;
  HttpSession& operator=(const HttpSession&) = delete;

  void run() { do_read(); }

 private:
  void do_read() {
    parser_.emplace();
    parser_->header_limit(8 * 1024);
    parser_->body_limit(0);  // no request here has a body
    stream_.expires_after(std::chrono::seconds(30));
    http::async_read(stream_, buf_, *parser_,
                     beast::bind_front_handler(&HttpSession::on_read, shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream) {
      stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
      return;
    }
    if (ec) {
      if (ec != beast::error::timeout && ec != net::error::operation_aborted &&
          ec != net::error::connection_reset)
        respond_error(http::status::bad_request, "bad request\n", 11, true);
      return;
    }
    http::request<http::empty_body> req = parser_->release();
    if (websocket::is_upgrade(req)) {
      if (!offers_subprotocol(req[http::field::sec_websocket_protocol])) {
        respond_error(http::status::bad_request,
                      "WebSocket subprotocol foxglove.websocket.v1 required\n", req.version(),
                      true);
        return;
      }
      if (sh_.ws_clients >= sh_.opt.max_clients) {
        sh_.log("refused a WebSocket client: at the client limit");
        respond_error(http::status::service_unavailable, "too many clients\n", req.version(), true);
        return;
      }
      auto ws = std::make_shared<WsSession>(stream_.release_socket(), sh_);
      sh_.sessions.push_back(ws);
      ws->run(std::move(req));
      return;
    }
    handle(req);
  }

  void handle(const http::request<http::empty_body>& req) {
    const bool head = req.method() == http::verb::head;
    if (req.method() != http::verb::get && !head) {
      http::response<http::string_body> res{http::status::method_not_allowed, req.version()};
      res.set(http::field::allow, "GET, HEAD");
      res.body() = "read-only: GET and HEAD only\n";
      finish(std::move(res), req.keep_alive());
      return;
    }
    std::string target(req.target());
    target = target.substr(0, target.find_first_of("?#"));
    std::optional<fs::path> file;
    if (!target.empty() && target[0] == '/') {
      if (target.rfind("/run/", 0) == 0)
        file = resolve_static(sh_.run_root, std::string_view(target).substr(5));
      else
        file = resolve_static(sh_.web_root, std::string_view(target).substr(1), "index.html");
    }
    if (!file) {
      respond_error(http::status::not_found, "not found\n", req.version(), !req.keep_alive());
      return;
    }
    http::file_body::value_type body;
    beast::error_code ec;
    body.open(file->c_str(), beast::file_mode::scan, ec);
    if (ec) {
      respond_error(http::status::not_found, "not found\n", req.version(), !req.keep_alive());
      return;
    }
    const auto size = body.size();
    if (head) {
      http::response<http::empty_body> res{http::status::ok, req.version()};
      headers(res, *file);
      res.content_length(size);
      finish(std::move(res), req.keep_alive());
      return;
    }
    http::response<http::file_body> res{std::piecewise_construct, std::make_tuple(std::move(body)),
                                        std::make_tuple(http::status::ok, req.version())};
    headers(res, *file);
    res.content_length(size);
    finish(std::move(res), req.keep_alive());
  }

  template <class Res>
  void headers(Res& res, const fs::path& file) {
    res.set(http::field::server, "swarmmap");
    res.set(http::field::content_type, mime_type(file));
    res.set(http::field::cache_control, "no-cache");
    res.set("X-Content-Type-Options", "nosniff");
  }

  void respond_error(http::status status, const std::string& text, unsigned version, bool close) {
    http::response<http::string_body> res{status, version};
    res.set(http::field::server, "swarmmap");
    res.set(http::field::content_type, "text/plain; charset=utf-8");
    res.body() = text;
    finish(std::move(res), !close);
  }

  template <class Body>
  void finish(http::response<Body>&& res, bool keep_alive) {
    res.keep_alive(keep_alive);
    res.prepare_payload();
    auto sp = std::make_shared<http::response<Body>>(std::move(res));
    http::async_write(stream_, *sp,
                      [self = shared_from_this(), sp](beast::error_code ec, std::size_t) {
                        if (ec || sp->need_eof()) {
                          beast::error_code ignored;
                          self->stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
                          return;
                        }
                        self->do_read();
                      });
  }

  beast::tcp_stream stream_;
  Shared& sh_;
  beast::flat_buffer buf_;
  std::optional<http::request_parser<http::empty_body>> parser_;
};

std::string make_server_info(const RunTopics& t) {
  std::string robots;
  for (const auto& r : t.robots()) robots += (robots.empty() ? "" : ",") + r;
  const json j{
      {"op", "serverInfo"},
      {"name", (t.is_live() ? "swarmmap live: " : "swarmmap replay: ") + t.name()},
      {"capabilities", json::array({"time"})},
      {"supportedEncodings", json::array()},
      {"metadata",
       {{"run", t.name()},
        {"robots", robots},
        {"robotRadius", fmt::format("{}", t.robot_radius_m())},
        {"startTime", std::to_string(t.start_ns())},
        {"endTime", std::to_string(t.end_ns())},
        {"live", t.is_live() ? "true" : "false"},
        {"playbackControl", "swarmmap.playbackControl.v1"}}},
      {"sessionId", std::to_string(std::chrono::system_clock::now().time_since_epoch().count())}};
  return j.dump();
}

std::string make_advertise(const RunTopics& t, int id_base) {
  json channels = json::array();
  for (const Channel& c : t.channels())
    channels.push_back({{"id", id_base + c.id},
                        {"topic", c.topic},
                        {"encoding", "json"},
                        {"schemaName", c.schema_name},
                        {"schema", schema_for(c.schema_name).dump()},
                        {"schemaEncoding", "jsonschema"}});
  return json{{"op", "advertise"}, {"channels", channels}}.dump();
}

// Live: what the run handed over since the last tick goes into the live topics; once the run
// has ended, the finished run directory is loaded and every client switched to it.
struct LiveState {
  RunTopics* topics = nullptr;
  LiveFeed* feed = nullptr;
  std::optional<RunTopics> replay;
  bool done = false;
};

void poll_live(LiveState& live, Shared& sh, net::io_context& ioc) {
  if (live.done) return;
  const bool finished = live.feed->finished();  // before consuming: no frame comes after it
  live.feed->consume([&](const LiveFeed::Frame& f) {
    for (const std::string& line : f.lines) {
      try {
        live.topics->ingest(line);
      } catch (const Error& e) {
        sh.log(std::string("live record skipped: ") + e.what());
      }
    }
  });
  if (!finished) return;
  live.done = true;
  sh.live_running = false;
  if (!live.feed->ok()) {
    sh.log("the run failed: stopping");
    ioc.stop();
    return;
  }
  live.topics->flush();
  std::vector<int> old_ids;
  for (const Channel& c : live.topics->channels()) old_ids.push_back(sh.id_base + c.id);
  try {
    live.replay.emplace(RunTopics::load(sh.opt.run_dir));
  } catch (const Error& e) {
    // Keep serving what the live view received, as a replay.
    sh.log(std::string("cannot load the finished run, serving what was received live: ") +
           e.what());
    for (const auto& w : sh.sessions)
      if (auto s = w.lock()) s->tick(Clock::now());
    return;
  }
  sh.id_base += static_cast<int>(live.topics->channels().size());
  sh.topics = &*live.replay;
  sh.advertise = make_advertise(*live.replay, sh.id_base);
  sh.server_info = make_server_info(*live.replay);
  if (sh.opt.on_replay) sh.opt.on_replay();
  for (const auto& w : sh.sessions)
    if (auto s = w.lock()) s->switch_to_replay(old_ids);
}

int serve_impl(const RunTopics& topics, LiveState* live, const ServerOptions& opt) {
  std::error_code fec;
  const fs::path web_root = fs::canonical(opt.web_root, fec);
  if (fec || !fs::is_directory(web_root))
    throw Error(opt.web_root, 0, "the viewer page is not built (run `make`, which runs npm ci)");
  const fs::path run_root = fs::canonical(opt.run_dir, fec);
  if (fec || !fs::is_directory(run_root)) throw Error(opt.run_dir, 0, "not a directory");

  Shared sh{&topics, opt, web_root, run_root, make_server_info(topics), make_advertise(topics, 0),
            {},      0,   0,        1};
  sh.live_running = live != nullptr;
  net::io_context ioc{1};
  tcp::acceptor acceptor(ioc);
  try {
    const tcp::endpoint ep{net::ip::make_address(opt.bind), static_cast<unsigned short>(opt.port)};
    acceptor.open(ep.protocol());
    acceptor.set_option(net::socket_base::reuse_address(true));
    acceptor.bind(ep);
    acceptor.listen(net::socket_base::max_listen_connections);
  } catch (const boost::system::system_error& e) {
    throw Error(fmt::format("cannot listen on {}:{}: {}", opt.bind, opt.port, e.code().message()));
  }
  if (opt.on_listening) opt.on_listening(acceptor.local_endpoint().port());

  std::function<void()> accept = [&] {
    acceptor.async_accept([&](beast::error_code ec, tcp::socket socket) {
      if (!ec) {
        if (sh.http_connections >= kMaxHttpConnections) {
          beast::error_code ignored;
          socket.close(ignored);
        } else {
          std::make_shared<HttpSession>(std::move(socket), sh)->run();
        }
      }
      if (acceptor.is_open()) accept();
    });
  };
  accept();

  net::steady_timer timer(ioc);
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(opt.tick_s));
  std::function<void()> tick = [&] {
    timer.expires_after(period);
    timer.async_wait([&](beast::error_code ec) {
      if (ec) return;
      if (live) poll_live(*live, sh, ioc);
      const auto now = Clock::now();
      std::erase_if(sh.sessions, [](const std::weak_ptr<WsSession>& w) { return w.expired(); });
      for (const auto& w : sh.sessions)
        if (auto s = w.lock()) s->tick(now);
      tick();
    });
  };
  tick();

  net::signal_set signals(ioc, SIGINT, SIGTERM);
  signals.async_wait([&](beast::error_code, int) { ioc.stop(); });
  ioc.run();
  return 0;
}

}  // namespace

int serve(const RunTopics& topics, const ServerOptions& opt) {
  return serve_impl(topics, nullptr, opt);
}

int serve_live(RunTopics& topics, LiveFeed& feed, const ServerOptions& opt) {
  LiveState live;
  live.topics = &topics;
  live.feed = &feed;
  return serve_impl(topics, &live, opt);
}

}  // namespace swarmmap::viewer
