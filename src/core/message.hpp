// A message between robots (or a robot and a fusion node): the envelope every transport
// carries (the simulated radio now, DDS later). Payloads are bytes (team/wire.hpp encodes them),
// so nothing but the envelope is shared between the simulator, the transports and the brains.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmmap {

struct Message {
  int from = -1;                      ///< sender node (robot index, or a fusion node's id)
  int to = -1;                        ///< receiver node, -1 = broadcast
  std::string topic;                  ///< "map_points", "merged_map", ...
  std::vector<std::uint8_t> payload;  ///< encoded content
};

}  // namespace swarmmap
