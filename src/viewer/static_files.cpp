#include "viewer/static_files.hpp"

#include <algorithm>
#include <cctype>

namespace swarmmap::viewer {

namespace fs = std::filesystem;

namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// True when `p` is `root` or lies below it (both canonical, compared component by component so
// that /a/bc is not taken to be inside /a/b).
bool inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q) {
    if (q == p.end() || *r != *q) return false;
  }
  return true;
}

}  // namespace

std::optional<std::string> percent_decode(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return std::nullopt;
    const int hi = hex_value(s[i + 1]), lo = hex_value(s[i + 2]);
    if (hi < 0 || lo < 0) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

std::optional<fs::path> resolve_static(const fs::path& canonical_root, std::string_view target,
                                       const std::string& index) {
  const std::optional<std::string> decoded = percent_decode(target);
  if (!decoded) return std::nullopt;
  const std::string& d = *decoded;
  if (d.find('\0') != std::string::npos || d.find('\\') != std::string::npos) return std::nullopt;
  fs::path rel;
  std::size_t start = 0;
  while (start <= d.size()) {
    const std::size_t slash = std::min(d.find('/', start), d.size());
    const std::string seg = d.substr(start, slash - start);
    start = slash + 1;
    if (seg.empty()) continue;               // a leading slash or "//": never an absolute path
    if (seg[0] == '.') return std::nullopt;  // ".", "..", hidden files
    rel /= seg;
  }
  if (d.empty() || d.back() == '/') {
    if (index.empty()) return std::nullopt;
    rel /= index;
  }
  if (rel.empty()) return std::nullopt;
  std::error_code ec;
  const fs::path resolved = fs::canonical(canonical_root / rel, ec);  // follows every symlink
  if (ec || !inside(canonical_root, resolved)) return std::nullopt;
  if (!fs::is_regular_file(resolved, ec) || ec) return std::nullopt;
  return resolved;
}

std::string mime_type(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".jsonl") return "application/x-ndjson";
  if (ext == ".csv") return "text/csv; charset=utf-8";
  if (ext == ".yaml") return "text/yaml; charset=utf-8";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".pgm") return "image/x-portable-graymap";
  if (ext == ".map") return "application/json";
  return "application/octet-stream";
}

}  // namespace swarmmap::viewer
