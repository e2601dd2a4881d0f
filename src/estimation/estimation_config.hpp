// behaviour.estimation: which estimator the brain runs (docs/behaviour.md) and its settings.
// One table (estimation_config.cpp) reads, writes back and documents every key; a new kind adds
// its settings there and itself to estimator_registry.cpp.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "core/config.hpp"
#include "estimation/thesis_dead_reckoning.hpp"

namespace swarmmap::estimation {

struct EstimationConfig {
  std::string kind = "thesis";  ///< a name of estimator_kinds()
  /// kind thesis: when the dead reckoning applies its equations while exploring.
  DeadReckoningMode dead_reckoning = DeadReckoningMode::Segment;
};

/// Reads a `behaviour.estimation` map strictly (unknown kinds and keys: Errors at their line).
EstimationConfig read_estimation_config(ConfigNode node);
/// Every setting, defaults included, in reading order.
YAML::Node to_yaml(const EstimationConfig& config);
/// The keys as a markdown table (docs/behaviour.md).
std::string estimation_keys_markdown();

}  // namespace swarmmap::estimation
