#include "core/data_path.hpp"

#include <filesystem>

namespace swarmmap {
namespace fs = std::filesystem;

std::vector<std::string> data_search_roots() {
  std::vector<std::string> roots;
  std::error_code ec;
  auto add_chain = [&](fs::path p) {
    for (; !p.empty(); p = p.parent_path()) {
      roots.push_back(p.string());
      if (p == p.root_path()) break;
    }
  };
  add_chain(fs::current_path(ec));
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add_chain(exe.parent_path());
  return roots;
}

std::optional<std::string> find_data_path(const std::string& relative) {
  std::error_code ec;
  for (const auto& r : data_search_roots()) {
    const fs::path p = fs::path(r) / relative;
    if (fs::exists(p, ec)) return p.string();
  }
  return std::nullopt;
}

}  // namespace swarmmap
