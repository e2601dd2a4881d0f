// The one reason every command gives when an input file cannot be read, so that a missing file
// reads the same in every command: "file does not exist" when nothing is at the path, else
// "cannot open file (<the system's reason>)". Used as Error(path, 0, open_failure_reason(path)).
#pragma once

#include <string>

namespace swarmmap {

/// Call right after the failed open (errno is read).
std::string open_failure_reason(const std::string& path);

}  // namespace swarmmap
