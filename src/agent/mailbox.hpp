// Messages in and out of a brain. The team module (DSCT membership, map sharing) will define the
// payloads and the transport; the agent only needs the envelope so that its step() has the shape
// a real robot's loop has: readings and received messages in, wheel command and messages out.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace swarmmap::agent {

struct Message {
  int from = -1;                      ///< sender robot index
  int to = -1;                        ///< receiver robot index, -1 = broadcast
  std::string topic;                  ///< "map_points", "goal", ...
  std::vector<std::uint8_t> payload;  ///< serialized content
};

using Inbox = std::vector<Message>;
using Outbox = std::vector<Message>;

}  // namespace swarmmap::agent
