// Every estimator kind by name. A new kind is one file (a class implementing Estimator) plus one
// line in estimator_registry.cpp; behaviour.estimation.kind then accepts its name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/robot_description.hpp"
#include "estimation/estimation_config.hpp"
#include "estimation/estimator.hpp"

namespace swarmmap::estimation {

struct EstimatorKind {
  const char* name;
  const char* meaning;  ///< one line for the docs
  std::unique_ptr<Estimator> (*make)(const RobotDescription& description,
                                     const EstimationConfig& config);
};

/// The kinds in docs order; the first is the default.
const std::vector<EstimatorKind>& estimator_kinds();
/// The estimator config.kind names (an Error for an unknown kind).
std::unique_ptr<Estimator> make_estimator(const RobotDescription& description,
                                          const EstimationConfig& config);

}  // namespace swarmmap::estimation
