// Every explorer kind by name. A new kind is one file (a class implementing Explorer, with its
// config keys) plus one entry in explorer_registry.cpp; behaviour.explorer.kind then accepts it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "core/rng.hpp"
#include "core/robot_description.hpp"
#include "explore/explorer.hpp"
#include "explore/explorer_config.hpp"

namespace swarmmap::explore {

struct ExplorerKind {
  const char* name;
  const char* meaning;  ///< one line for the docs
  /// The kind's keys (everything but `kind`) from the explorer map into the config.
  void (*read)(ConfigNode& node, ExplorerConfig& config);
  void (*write)(const ExplorerConfig& config, YAML::Node& node);
  std::string (*keys_markdown)();
  /// `rng`: the robot's brain stream; the explorer derives its own from it.
  std::unique_ptr<Explorer> (*make)(const RobotDescription& description,
                                    const ExplorerConfig& config, const Rng& rng);
};

/// The kinds in docs order; the first is the default.
const std::vector<ExplorerKind>& explorer_kinds();
/// The explorer config.kind names (an Error for an unknown kind).
std::unique_ptr<Explorer> make_explorer(const RobotDescription& description,
                                        const ExplorerConfig& config, const Rng& rng);

}  // namespace swarmmap::explore
