#include "core/line_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

#include "core/io_error.hpp"

namespace swarmmap {

LineFile::LineFile(std::string path) : path_(std::move(path)) {
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) throw IoError(path_, "cannot create", errno);
  buf_.reserve(kFlushBytes + 4096);
}

LineFile::~LineFile() {
  if (fd_ >= 0) ::close(fd_);
}

void LineFile::line(std::string_view text) {
  buf_.append(text);
  buf_ += '\n';
  if (buf_.size() >= kFlushBytes) flush();
}

void LineFile::lines(std::string_view text) {
  if (text.empty()) return;
  if (text.back() != '\n') throw std::logic_error("LineFile::lines: text must end with a newline");
  buf_.append(text);
  if (buf_.size() >= kFlushBytes) flush();
}

void LineFile::flush() {
  if (fd_ < 0) throw std::logic_error("LineFile: " + path_ + " is closed");
  std::string_view rest = buf_;
  while (!rest.empty()) {
    const ssize_t n = ::write(fd_, rest.data(), rest.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      buf_.clear();
      throw IoError(path_, "cannot write", err);
    }
    rest.remove_prefix(static_cast<std::size_t>(n));
  }
  buf_.clear();
}

void LineFile::close() {
  flush();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) throw IoError(path_, "cannot write", errno);
}

}  // namespace swarmmap
