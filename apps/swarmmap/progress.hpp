// Progress on stderr, the one way every command reports it: a bar redrawn in place ("\r") only
// when stderr is a terminal (isatty), so that a log never collects dozens of percentages on one
// line; when stderr is not a terminal nothing is drawn, and the command prints its result lines
// only. Redraws are limited to whole-percent changes.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <string>

namespace swarmmap::cli {

/// True when progress may be drawn: stderr is a terminal and the command was not told --quiet.
inline bool progress_wanted(bool quiet = false) {
  return !quiet && ::isatty(STDERR_FILENO);
}

class ProgressBar {
 public:
  /// `label`: what is progressing ("scen", "run"). Disabled when !progress_wanted(quiet).
  explicit ProgressBar(std::string label, bool quiet = false)
      : label_(std::move(label)), on_(progress_wanted(quiet)) {}
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;
  ~ProgressBar() { finish(); }

  /// fraction in [0, 1]; `detail` follows the percentage (for example "120/240 problems").
  void update(double fraction, const std::string& detail = {}) {
    if (!on_) return;
    const int pct = static_cast<int>(fraction * 100.0 + 1e-9);
    if (pct == last_ && detail.empty()) return;
    last_ = pct;
    const int n = pct * kWidth / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d %%%s%s", label_.c_str(), std::string(n, '#').c_str(),
                 std::string(kWidth - n, ' ').c_str(), pct, detail.empty() ? "" : "  ",
                 detail.c_str());
    std::fflush(stderr);
    drawn_ = true;
  }
  /// Ends the bar's line (once); nothing when nothing was drawn.
  void finish() {
    if (drawn_) std::fputc('\n', stderr);
    drawn_ = false;
  }
  bool enabled() const { return on_; }

 private:
  static constexpr int kWidth = 30;
  std::string label_;
  bool on_;
  bool drawn_ = false;
  int last_ = -1;
};

}  // namespace swarmmap::cli
