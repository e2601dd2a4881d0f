// Messages in and out of a brain: the envelope (core/message.hpp) in lists, so that step() has
// the shape a real robot's loop has: readings and received messages in, wheel command and
// messages out. The team module defines the payloads; the transport delivers them.
#pragma once

#include <vector>

#include "core/message.hpp"

namespace swarmmap::agent {

using Message = swarmmap::Message;
using Inbox = std::vector<Message>;
using Outbox = std::vector<Message>;

}  // namespace swarmmap::agent
