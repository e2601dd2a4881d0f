#include "estimation/estimation_config.hpp"

#include "core/config_table.hpp"
#include "core/kind_registry.hpp"
#include "estimation/estimator_registry.hpp"

namespace swarmmap::estimation {

namespace {
const ConfigTable<EstimationConfig>& table() {
  static const ConfigTable<EstimationConfig> t = [] {
    ConfigTable<EstimationConfig> x;
    x.choice(
        "kind", [](auto& c) -> auto& { return c.kind; }, kind_choices(estimator_kinds()),
        "the estimator (see the kinds below)");
    x.choice(
        "dead_reckoning", [](auto& c) -> auto& { return c.dead_reckoning; },
        std::vector<std::pair<std::string, DeadReckoningMode>>{
            {"segment", DeadReckoningMode::Segment}, {"continuous", DeadReckoningMode::Continuous}},
        "kind thesis: apply the equations at each node (the text) or every step");
    return x;
  }();
  return t;
}
}  // namespace

EstimationConfig read_estimation_config(ConfigNode n) {
  return table().read_map(n);
}

YAML::Node to_yaml(const EstimationConfig& c) {
  return table().to_yaml(c);
}

std::string estimation_keys_markdown() {
  std::string md = table().markdown(EstimationConfig{}, "estimation.");
  md += "\nKinds:\n\n";
  for (const EstimatorKind& k : estimator_kinds())
    md += fmt::format("- `{}`: {}\n", k.name, k.meaning);
  return md;
}

}  // namespace swarmmap::estimation
