#include "viewer/live_feed.hpp"

#include <memory>

namespace swarmmap::viewer {

LiveFeed::LiveFeed(std::size_t capacity) : queue_(capacity) {}

LiveFeed::~LiveFeed() {
  Frame* f = nullptr;
  while (queue_.pop(f)) delete f;
}

bool LiveFeed::offer(double t_s, std::vector<std::string>&& lines) {
  offered_.fetch_add(1, std::memory_order_relaxed);
  if (queue_.write_available() == 0) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  auto f = std::make_unique<Frame>(Frame{t_s, std::move(lines)});
  if (!queue_.push(f.get())) {  // only this thread pushes: cannot fail after the check
    dropped_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  f.release();
  return true;
}

void LiveFeed::finish(bool ok) {
  ok_.store(ok, std::memory_order_release);
  finished_.store(true, std::memory_order_release);
}

std::size_t LiveFeed::consume(const std::function<void(const Frame&)>& fn) {
  std::size_t n = 0;
  Frame* f = nullptr;
  while (queue_.pop(f)) {
    const std::unique_ptr<Frame> owned(f);
    fn(*owned);
    ++n;
  }
  return n;
}

}  // namespace swarmmap::viewer
