// A line-by-line output file (trajectory.csv, events.jsonl, viewer.jsonl) that only ever holds
// whole lines, also after kill -9: lines are gathered in a buffer and handed to the kernel with
// one write(2) per flush, always ending at a line end (never stdio, whose buffer is written in
// fixed-size blocks that cut lines anywhere). A killed process therefore leaves a file that ends
// with '\n' and lacks at most the lines of its last unflushed buffer. (The one residual window:
// Linux copies a write(2) page by page and stops between pages for a fatal signal, so a SIGKILL
// landing inside the kernel's copy of a flush, a few microseconds per 64 KiB, could still end the
// file at a page boundary; stdio, by contrast, leaves a cut line almost every time.) Every write
// and the close are checked: a failure is an IoError naming the file and the system's reason.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace swarmmap {

class LineFile {
 public:
  /// Creates or truncates path (a symbolic link is followed; a FIFO or device is written
  /// in place). IoError when it cannot be opened.
  explicit LineFile(std::string path);
  /// Closes the file. What is still buffered is dropped: call close() to keep it.
  ~LineFile();
  LineFile(const LineFile&) = delete;
  LineFile& operator=(const LineFile&) = delete;

  /// Appends one line (text without its '\n'). Writes the buffer out once it holds
  /// kFlushBytes or more.
  void line(std::string_view text);
  /// Appends text made of whole lines (it must end with '\n').
  void lines(std::string_view text);
  /// Writes everything buffered (whole lines) with one write(2).
  void flush();
  /// flush(), then close(2), both checked.
  void close();

  const std::string& path() const { return path_; }

  /// Buffer size past which the buffered lines are written.
  static constexpr std::size_t kFlushBytes = std::size_t{1} << 16;

 private:
  std::string path_;
  int fd_ = -1;
  std::string buf_;
};

}  // namespace swarmmap
