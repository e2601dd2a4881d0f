// A registry of kinds (estimators, explorers, maps, ...) is a std::vector of entries, each with a
// `name` (const char*); these find an entry by name and list the names, for the factories and
// the config readers that accept `kind: NAME`.
#pragma once

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/text.hpp"

namespace swarmmap {

/// The entry of that name, or nullptr.
template <typename Kind>
const Kind* find_kind(const std::vector<Kind>& kinds, const std::string& name) {
  for (const Kind& k : kinds)
    if (name == k.name) return &k;
  return nullptr;
}

/// The entry of that name; an Error "<what>: unknown kind 'x' (kinds: a, b) (did you mean 'a'?)"
/// otherwise (the suggestion only for a near spelling).
template <typename Kind>
const Kind& kind_named(const std::vector<Kind>& kinds, const std::string& name, const char* what) {
  if (const Kind* k = find_kind(kinds, name)) return *k;
  std::vector<std::string> names;
  for (const Kind& k : kinds) names.emplace_back(k.name);
  throw Error(fmt::format("{}: unknown kind {} (kinds: {}){}", what, quote_text(name),
                          fmt::join(names, ", "), did_you_mean(name, names)));
}

/// The names as choices for ConfigTable::choice (each name standing for itself).
template <typename Kind>
std::vector<std::pair<std::string, std::string>> kind_choices(const std::vector<Kind>& kinds) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Kind& k : kinds) out.emplace_back(k.name, k.name);
  return out;
}

}  // namespace swarmmap
