#include "explore/explorer_registry.hpp"

#include "core/kind_registry.hpp"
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
  };
  return kinds;
}

std::unique_ptr<Explorer> make_explorer(const RobotDescription& d, const ExplorerConfig& c,
                                        const Rng& rng) {
  return kind_named(explorer_kinds(), c.kind, "explorer").make(d, c, rng);
}

}  // namespace swarmmap::explore
