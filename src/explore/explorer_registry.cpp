#include "explore/explorer_registry.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/kind_registry.hpp"
#include "explore/frontier_explorer_agent.hpp"
#include "explore/thesis_explorer.hpp"

namespace swarmmap::explore {

const std::vector<ExplorerKind>& explorer_kinds() {
  static const std::vector<ExplorerKind> kinds{
      {"thesis",
       "the thesis's reactive rules (prototypes 1 and 2): straight segments, a turn decided at "
       "each stop from the ring readings; never ends by itself",
       read_thesis_explorer_keys, write_thesis_explorer_keys, thesis_explorer_keys_markdown,
       [](const RobotDescription& d, const ExplorerConfig& c,
          const Rng& rng) -> std::unique_ptr<Explorer> {
         return std::make_unique<ThesisExplorer>(d, c.thesis, rng.derive("thesis_explorer"));
       }},
      {"frontier",
       "frontier exploration (Yamauchi 1997) on the robot's occupancy grid: goals chosen by "
       "gain against path cost, driven to by the navigator; ends explored, time_up or stuck",
       read_frontier_explorer_keys, write_frontier_explorer_keys, frontier_explorer_keys_markdown,
       [](const RobotDescription&, const ExplorerConfig& c,
          const Rng&) -> std::unique_ptr<Explorer> {
         return std::make_unique<FrontierExplorerAgent>(c.frontier);
       }},
  };
  return kinds;
}

std::unique_ptr<Explorer> make_explorer(const RobotDescription& d, const ExplorerConfig& c,
                                        const Rng& rng) {
  return kind_named(explorer_kinds(), c.kind, "explorer").make(d, c, rng);
}

}  // namespace swarmmap::explore
