// Output files that are never seen half-written: the content goes to a temporary file beside the
// target ("<target>.tmp.<pid>.<n>") and is renamed over the target when complete, so an
// interrupted command leaves either the old file or the new one. Every write, close and rename is
// checked: a failure is an IoError naming the file and the system's reason, and the temporary
// file is removed. What is not a regular file is never replaced:
//   - a symbolic link is followed, and its target replaced (the link stays a link);
//   - a FIFO, a character or block device is written directly (no temporary, no rename);
//   - the path "-" is standard output.
// Appending logs (events.jsonl, trajectory.csv) are core/line_file.hpp instead.
// The guarantee is against an interrupted process (Ctrl-C, kill -9), not against a power loss:
// nothing is fsync'ed.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace swarmmap {

/// Writes bytes to path atomically (as above). IoError naming the path on any failure.
void write_file_atomic(const std::string& path, std::string_view content);

/// The largest input file read_file accepts by default (bytes): far above any world, map,
/// scenario or log the project reads, far below the memory of the machines it runs on.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{1} << 30;

/// Reads a whole file; Error naming the path when it cannot be read or holds more than
/// `max_bytes` (a FIFO or device is read as a stream, up to the same bound).
std::string read_file(const std::string& path, std::size_t max_bytes = kMaxInputFileBytes);

/// All or none of a command's files: while a group is alive, every write_file_atomic on this
/// thread writes its temporary file (so a failed write is found at once) but defers the rename
/// (and a FIFO/device/stdout write) to commit(). A group destroyed without commit() removes its
/// temporary files, so a command that fails part-way has replaced nothing. Groups do not nest.
class AtomicWriteGroup {
 public:
  AtomicWriteGroup();
  ~AtomicWriteGroup();
  AtomicWriteGroup(const AtomicWriteGroup&) = delete;
  AtomicWriteGroup& operator=(const AtomicWriteGroup&) = delete;

  /// Puts every staged file in place, in the order written. IoError when a rename or a direct
  /// write fails (the temporary files not yet renamed are removed).
  void commit();

  struct Staged {
    std::string target;   ///< the file as it will be
    std::string tmp;      ///< its temporary file ("" for a direct write)
    std::string content;  ///< a direct write's bytes (FIFO, device, stdout)
  };

 private:
  friend void write_file_atomic(const std::string& path, std::string_view content);
  std::vector<Staged> staged_;
};

}  // namespace swarmmap
