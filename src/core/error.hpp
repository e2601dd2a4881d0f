// swarmmap::Error: bad input (a file, a flag, a value). Carries where it came from so the CLI
// can print one line "file:line: what" and exit with status 2. Internal failures are other
// exceptions (exit 1); expected algorithm outcomes are status values, never exceptions.
#pragma once

#include <stdexcept>
#include <string>

namespace swarmmap {

class Error : public std::runtime_error {
 public:
  /// An error about a file; line is 1-based, 0 when no line applies.
  Error(std::string file, int line, const std::string& what);
  /// An error with no file (a command-line flag, say).
  explicit Error(const std::string& what);

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  /// The message alone, without the "file:line: " prefix.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_ = 0;
  std::string message_;
};

}  // namespace swarmmap
