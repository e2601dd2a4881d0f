#include "core/atomic_file.hpp"

#include <fmt/format.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "core/io_error.hpp"
#include "core/open_failure.hpp"

namespace swarmmap {

namespace {

namespace fs = std::filesystem;

thread_local AtomicWriteGroup* active_group = nullptr;

// write(2) until everything is out (a short count is not an error; EINTR is retried).
void write_all(int fd, std::string_view s, const std::string& path) {
  while (!s.empty()) {
    const ssize_t n = ::write(fd, s.data(), s.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw IoError(path, "cannot write", errno);
    }
    s.remove_prefix(static_cast<std::size_t>(n));
  }
}

// The file a path finally names: symbolic links followed (a relative link from its own
// directory), as open(2) would, but also for a target that does not exist yet. A loop ends
// with ELOOP like open(2).
std::string follow_links(const std::string& path) {
  std::string p = path;
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return p;
    char buf[PATH_MAX];
    const ssize_t n = ::readlink(p.c_str(), buf, sizeof buf - 1);
    if (n < 0) throw IoError(path, "cannot read the symbolic link " + p, errno);
    const fs::path link(std::string(buf, static_cast<std::size_t>(n)));
    p = link.is_absolute() ? link.string() : (fs::path(p).parent_path() / link).string();
  }
  throw IoError(path, "cannot follow the symbolic links", ELOOP);
}

// A FIFO or a device (or "-"): written in place, never renamed over.
bool is_special(const std::string& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) != 0) return false;
  if (S_ISDIR(st.st_mode)) throw IoError(target, "cannot write", EISDIR);
  return S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode);
}

void write_direct(const std::string& target, std::string_view content) {
  if (target == "-") {
    // Whatever stdio holds for stdout goes first, so the output keeps its order.
    if (std::fflush(stdout) != 0) throw IoError("-", "cannot write to standard output", errno);
    write_all(STDOUT_FILENO, content, "standard output");
    return;
  }
  const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw IoError(target, "cannot open", errno);
  try {
    write_all(fd, content, target);
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw IoError(target, "cannot write", errno);
}

// Writes content to a new temporary file beside target; returns its name. On failure the
// temporary file is removed and IoError names the target and the temporary file.
std::string write_temporary(const std::string& target, std::string_view content) {
  static std::atomic<unsigned> counter{0};
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    tmp = target + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && (errno != EEXIST || attempt >= 100))
      throw IoError(target, "cannot create the temporary file " + tmp, errno);
  }
  try {
    write_all(fd, content, target);
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw IoError(target, "cannot write", err);
  }
  return tmp;
}

void put_in_place(const std::string& tmp, const std::string& target) {
  if (std::rename(tmp.c_str(), target.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    throw IoError(target, "cannot rename the temporary file " + tmp + " into place", err);
  }
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view content) {
  const std::string target = path == "-" ? path : follow_links(path);
  const bool direct = target == "-" || is_special(target);
  if (AtomicWriteGroup* g = active_group) {
    if (direct)
      g->staged_.push_back({target, "", std::string(content)});
    else
      g->staged_.push_back({target, write_temporary(target, content), ""});
    return;
  }
  if (direct)
    write_direct(target, content);
  else
    put_in_place(write_temporary(target, content), target);
}

AtomicWriteGroup::AtomicWriteGroup() {
  if (active_group) throw std::logic_error("AtomicWriteGroup: groups do not nest");
  active_group = this;
}

AtomicWriteGroup::~AtomicWriteGroup() {
  if (active_group == this) active_group = nullptr;
  for (const Staged& s : staged_)
    if (!s.tmp.empty()) ::unlink(s.tmp.c_str());
}

void AtomicWriteGroup::commit() {
  active_group = nullptr;
  for (std::size_t i = 0; i < staged_.size(); ++i) {
    Staged& s = staged_[i];
    if (s.tmp.empty()) {
      write_direct(s.target, s.content);
    } else {
      const std::string tmp = std::move(s.tmp);
      s.tmp.clear();  // renamed or removed by put_in_place: the destructor leaves it alone
      put_in_place(tmp, s.target);
    }
  }
  staged_.clear();
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, 0, open_failure_reason(path));
  // Read in blocks up to the bound rather than asking for the size: a FIFO or a device (an
  // include of /dev/zero, say) has none, and must end in an error, not in memory exhaustion.
  std::string text;
  char block[1 << 16];
  while (in) {
    in.read(block, sizeof block);
    const auto got = static_cast<std::size_t>(in.gcount());
    if (text.size() + got > max_bytes)
      throw Error(path, 0,
                  fmt::format("larger than {} MiB, the limit for an input file", max_bytes >> 20));
    text.append(block, got);
  }
  if (in.bad()) throw Error(path, 0, "read failed");
  return text;
}

}  // namespace swarmmap
