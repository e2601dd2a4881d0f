// swarmmap::IoError: an output that could not be written (a full disk, a missing permission, a
// directory that cannot be made). Not bad input: the CLI prints one line naming the file, what
// it was doing and the system's reason (strerror and the errno name), and exits with
// kIoErrorExitStatus. Deliberately not a swarmmap::Error, so code that recovers from bad input
// never swallows a failed write.
#pragma once

#include <stdexcept>
#include <string>

namespace swarmmap {

/// The CLI's exit status for an I/O failure: sysexits.h's EX_IOERR (0 success, 1 internal
/// failure, 2 bad input).
inline constexpr int kIoErrorExitStatus = 74;

class IoError : public std::runtime_error {
 public:
  /// path: the file concerned; action: what failed ("cannot write"); err: the errno value.
  IoError(std::string path, const std::string& action, int err);

  const std::string& path() const { return path_; }
  int error_number() const { return errno_; }

 private:
  std::string path_;
  int errno_ = 0;
};

/// "No space left on device (ENOSPC)": the system's text and the errno name.
std::string errno_text(int err);

}  // namespace swarmmap
