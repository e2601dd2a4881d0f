// The hand-over of a live run's frames (runner/viewer_recording.hpp: one period's records) from
// the simulation thread to the server thread: a bounded, lock-free single-producer single-
// consumer queue. The simulation never waits on it: offer() fails at once when the queue is
// full (the frame is dropped and the recorder sends the whole state with its next frame), so a
// slow server or viewer never slows or changes the run.
#pragma once

#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace swarmmap::viewer {

class LiveFeed {
 public:
  struct Frame {
    double t_s = 0.0;                ///< simulated time of the period (s)
    std::vector<std::string> lines;  ///< records (docs/viewer.md)
  };

  /// capacity: frames waiting at most (256 = 25.6 s of simulated time at 10 Hz).
  explicit LiveFeed(std::size_t capacity = 256);
  ~LiveFeed();
  LiveFeed(const LiveFeed&) = delete;
  LiveFeed& operator=(const LiveFeed&) = delete;

  /// Producer (the simulation thread): queues a frame; false, at once, when the queue is full.
  bool offer(double t_s, std::vector<std::string>&& lines);
  /// Producer, last: the run ended; ok = its run directory is complete.
  void finish(bool ok);

  /// Consumer (the server thread): every frame queued, oldest first; how many.
  std::size_t consume(const std::function<void(const Frame&)>& f);
  /// Consumer: the run has ended (and every frame was queued before this turned true).
  bool finished() const { return finished_.load(std::memory_order_acquire); }
  bool ok() const { return ok_.load(std::memory_order_acquire); }
  std::int64_t offered() const { return offered_.load(std::memory_order_relaxed); }
  std::int64_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  boost::lockfree::spsc_queue<Frame*> queue_;
  std::atomic<bool> finished_{false}, ok_{false};
  std::atomic<std::int64_t> offered_{0}, dropped_{0};
};

}  // namespace swarmmap::viewer
