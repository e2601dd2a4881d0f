// Output files that are never seen half-written: the content goes to "<path>.tmp" and is
// renamed over the target when complete, so an interrupted run leaves either the old file or the
// new one. Appending logs (events.jsonl, trajectory.csv) instead flush whole lines.
#pragma once

#include <string>
#include <string_view>

namespace swarmmap {

/// Writes bytes to path atomically (temp file + rename). Throws Error naming the path on failure.
void write_file_atomic(const std::string& path, std::string_view content);

/// Reads a whole file; Error naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace swarmmap
