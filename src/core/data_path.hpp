// Finding the project's data folders (profiles/, worlds/, scenarios/) from wherever swarmmap
// runs: the current directory and its parents, then the running executable's folder and its
// parents (build/swarmmap sits one level below the repository root).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace swarmmap {

/// The folders searched, in order.
std::vector<std::string> data_search_roots();
/// The first root/relative that exists as a file or folder, or nullopt.
std::optional<std::string> find_data_path(const std::string& relative);

}  // namespace swarmmap
