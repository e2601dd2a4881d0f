// behaviour.explorer: which explorer the brain runs (docs/behaviour.md) and its settings. `kind`
// picks an entry of explorer_registry.cpp, whose own table reads, writes back and documents the
// kind's keys; the other kinds' settings keep their defaults.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "explore/frontier_explorer_config.hpp"
#include "explore/thesis_explorer_config.hpp"

namespace swarmmap::explore {

struct ExplorerConfig {
  std::string kind = "thesis";      ///< a name of explorer_kinds()
  ThesisExplorerConfig thesis;      ///< kind thesis (prototypes 1 and 2)
  FrontierExplorerConfig frontier;  ///< kind frontier
};

/// Reads a `behaviour.explorer` map strictly: unknown kinds, keys and values are Errors at
/// their line.
ExplorerConfig read_explorer_config(ConfigNode node);
/// `kind` and the kind's settings, defaults included, in reading order.
YAML::Node to_yaml(const ExplorerConfig& config);
/// Every kind's keys as markdown tables (docs/behaviour.md).
std::string explorer_keys_markdown();

/// The thesis explorer's keys (kind thesis), read into / written from c.thesis; validated.
void read_thesis_explorer_keys(ConfigNode& node, ExplorerConfig& c);
void write_thesis_explorer_keys(const ExplorerConfig& c, YAML::Node& node);
std::string thesis_explorer_keys_markdown();

/// The frontier explorer's keys (kind frontier, read_frontier_explorer_config), into c.frontier.
void read_frontier_explorer_keys(ConfigNode& node, ExplorerConfig& c);
void write_frontier_explorer_keys(const ExplorerConfig& c, YAML::Node& node);
std::string frontier_explorer_keys_markdown();

}  // namespace swarmmap::explore
