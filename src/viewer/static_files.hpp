// Read-only file serving for the viewer: which file, if any, an HTTP request target names under
// a root folder. A request is refused (nullopt) when, after percent-decoding, it contains a NUL,
// a backslash, a `.` or `..` segment or a segment starting with `.` (hidden files), or when the
// file it names, with every symlink resolved, lies outside the root or is not a regular file
// (so no directory is ever listed).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace swarmmap::viewer {

/// `%XX` decoded; nullopt on a malformed escape. `+` is left alone (paths, not form data).
std::optional<std::string> percent_decode(std::string_view s);

/// The file `target` (the URL path after the prefix, query and fragment removed by the caller)
/// names under `canonical_root` (already std::filesystem::canonical), or nullopt.
/// An empty target or one ending in `/` names `index` in that folder when `index` is not empty.
std::optional<std::filesystem::path> resolve_static(const std::filesystem::path& canonical_root,
                                                    std::string_view target,
                                                    const std::string& index = "");

/// The Content-Type for a file name by its extension (application/octet-stream when unknown).
std::string mime_type(const std::filesystem::path& file);

}  // namespace swarmmap::viewer
