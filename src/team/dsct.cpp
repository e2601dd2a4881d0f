#include "team/dsct.hpp"

#include <algorithm>

namespace swarmmap::team {

namespace {
constexpr double kEps = 1e-9;  // times are sums of steps: compare with a tolerance
}  // namespace

const ConfigTable<DsctConfig>& dsct_config_table() {
  static const ConfigTable<DsctConfig> table = [] {
    ConfigTable<DsctConfig> t;
    t.number(
         "heartbeat_period_s", [](auto& c) -> auto& { return c.heartbeat_period_s; }, 0.01, 3600.0,
         "heartbeats (master and members) this often (s)")
        .integer(
            "missed_heartbeats", [](auto& c) -> auto& { return c.missed_heartbeats; }, 1, 1000,
            "a member or master silent this many heartbeat periods is dropped (the timeout)")
        .number(
            "join_retry_s", [](auto& c) -> auto& { return c.join_retry_s; }, 0.01, 3600.0,
            "an unanswered join request is repeated this often (s); keep it below the "
            "timeout, so that a searching robot keeps the larger ids waiting");
    return t;
  }();
  return table;
}

const char* role_name(Role r) {
  switch (r) {
    case Role::Searching:
      return "searching";
    case Role::Member:
      return "member";
    case Role::Master:
      return "master";
  }
  return "?";
}

const char* event_name(DsctEvent::Kind k) {
  switch (k) {
    case DsctEvent::Kind::BecameMaster:
      return "became_master";
    case DsctEvent::Kind::Joined:
      return "joined";
    case DsctEvent::Kind::MemberJoined:
      return "member_joined";
    case DsctEvent::Kind::MemberDropped:
      return "member_dropped";
    case DsctEvent::Kind::MasterLost:
      return "master_lost";
    case DsctEvent::Kind::MasterChanged:
      return "master_changed";
    case DsctEvent::Kind::SteppedDown:
      return "stepped_down";
  }
  return "?";
}

DsctNode::DsctNode(int id, int address, DsctConfig config, double start_s)
    : id_(id),
      address_(address),
      cfg_(config),
      search_since_s_(start_s),
      next_heartbeat_s_(start_s),
      next_join_s_(start_s) {
  addresses_[id] = address;
}

std::vector<int> DsctNode::member_ids() const {
  std::vector<int> ids;
  for (const Member& m : members_) ids.push_back(m.id);
  return ids;
}

std::vector<DsctEvent> DsctNode::take_events() {
  return std::exchange(events_, {});
}

bool DsctNode::has_member(int id) const {
  return std::any_of(members_.begin(), members_.end(),
                     [id](const Member& m) { return m.id == id; });
}

void DsctNode::add_member(int id, int address) {
  auto it = std::lower_bound(members_.begin(), members_.end(), id,
                             [](const Member& m, int v) { return m.id < v; });
  if (it != members_.end() && it->id == id) {
    it->address = static_cast<std::uint16_t>(address);
    return;
  }
  members_.insert(it, Member{static_cast<std::uint16_t>(id), static_cast<std::uint16_t>(address)});
}

void DsctNode::remove_member(int id) {
  std::erase_if(members_, [id](const Member& m) { return m.id == id; });
  last_heard_s_.erase(id);
}

int DsctNode::address_of(int id) const {
  const auto it = addresses_.find(id);
  if (it != addresses_.end()) return it->second;
  for (const Member& m : members_)
    if (m.id == id) return m.address;
  return -1;  // unknown: broadcast, the packet names its master
}

JoinAccept DsctNode::join_accept() const {
  return JoinAccept{term_, static_cast<std::uint16_t>(id_), list_version_, members_};
}

MemberList DsctNode::member_list() const {
  return MemberList{term_, static_cast<std::uint16_t>(id_), list_version_, members_};
}

void DsctNode::follow(int master, double now_s, bool confirmed) {
  if (master_ != master) event(DsctEvent::Kind::MasterChanged, now_s, master);
  role_ = Role::Member;
  master_ = master;
  master_confirmed_ = confirmed;
  accepted_ = false;
  last_master_s_ = now_s;
  next_join_s_ = now_s;  // ask to join at once
  next_heartbeat_s_ = now_s;
  last_heard_s_.clear();
  list_term_ = 0;  // no list of this master's yet
}

void DsctNode::become_master(double now_s, int previous) {
  role_ = Role::Master;
  master_ = id_;
  master_confirmed_ = true;
  accepted_ = true;
  ++term_;
  list_version_ = 0;
  add_member(id_, address_);
  // The inherited list: each member gets one timeout to be heard from before it is dropped.
  last_heard_s_.clear();
  for (const Member& m : members_)
    if (m.id != id_) last_heard_s_[m.id] = now_s;
  event(DsctEvent::Kind::BecameMaster, now_s, previous);
  send(-1, MasterAnnounce{term_, static_cast<std::uint16_t>(id_),
                          static_cast<std::uint16_t>(previous < 0 ? id_ : previous)});
  send(-1, member_list());
  next_heartbeat_s_ = now_s;
}

void DsctNode::elect(double now_s) {
  const int lost = master_;
  event(DsctEvent::Kind::MasterLost, now_s, lost);
  remove_member(lost);
  add_member(id_, address_);
  // Every member runs the same rule on (nearly) the same list, so they agree without messages;
  // where lists differ, two masters may rise, and the smaller id wins when they hear each other.
  const int candidate = members_.front().id;
  if (candidate == id_) {
    become_master(now_s, lost);
  } else {
    follow(candidate, now_s, false);
  }
}

void DsctNode::on_master_heard(int master, std::uint32_t term, int /*address*/, double now_s) {
  switch (role_) {
    case Role::Searching:
      follow(master, now_s, true);
      term_ = term;
      return;
    case Role::Member:
      if (master == master_) {
        last_master_s_ = now_s;
        master_confirmed_ = true;
        term_ = std::max(term_, term);
      } else if (master < master_ || !master_confirmed_) {
        follow(master, now_s, true);
        term_ = term;
      }
      return;
    case Role::Master:
      if (master < id_) {
        event(DsctEvent::Kind::SteppedDown, now_s, master);
        // Tell this star where to go before leaving it.
        send(-1, MasterAnnounce{term_, static_cast<std::uint16_t>(master),
                                static_cast<std::uint16_t>(id_)});
        follow(master, now_s, true);
        term_ = term;
      }
      return;
  }
}

void DsctNode::receive(const Packet& p, int from_address, double now_s) {
  const int s = p.sender;
  if (s == id_) return;
  addresses_[s] = from_address;
  std::visit([&](const auto& m) { on(m, s, from_address, now_s); }, p.payload);
}

void DsctNode::on(const JoinRequest& m, int s, int /*from*/, double now_s) {
  addresses_[s] = m.address;
  if (role_ == Role::Master) {
    if (!has_member(s)) {
      add_member(s, m.address);
      ++list_version_;
      event(DsctEvent::Kind::MemberJoined, now_s, s);
      send(-1, member_list());
    }
    last_heard_s_[s] = now_s;
    send(m.address, join_accept());
  } else if (role_ == Role::Searching) {
    last_heard_s_[s] = now_s;  // another searcher: a smaller one keeps us waiting
  }
}

void DsctNode::on(const JoinAccept& m, int s, int from, double now_s) {
  on(MemberList{m.term, m.master, m.list_version, m.members}, s, from, now_s);
}

void DsctNode::on(const MemberList& m, int s, int from, double now_s) {
  if (m.master != s) return;
  on_master_heard(s, m.term, from, now_s);
  if (role_ != Role::Member || master_ != s) return;
  // Sorted by id and without repeats whatever the packet held: the election takes the first.
  members_ = m.members;
  std::sort(members_.begin(), members_.end(),
            [](const Member& a, const Member& b) { return a.id < b.id; });
  members_.erase(std::unique(members_.begin(), members_.end(),
                             [](const Member& a, const Member& b) { return a.id == b.id; }),
                 members_.end());
  list_term_ = m.term;
  list_version_ = m.list_version;
  const bool in = has_member(id_);
  if (in && !accepted_) event(DsctEvent::Kind::Joined, now_s, s);
  if (!in) next_join_s_ = std::min(next_join_s_, now_s);  // not (or no longer) in: ask
  accepted_ = in;
}

void DsctNode::on(const Heartbeat& m, int s, int from, double now_s) {
  if (m.master == s) {
    on_master_heard(s, m.term, from, now_s);
    return;
  }
  if (role_ != Role::Master || m.master != id_) return;
  if (!has_member(s)) {  // dropped while it could not be heard; alive after all
    add_member(s, from);
    ++list_version_;
    event(DsctEvent::Kind::MemberJoined, now_s, s);
    send(-1, member_list());
  }
  // A member holding another list than ours (it missed a MemberList) gets ours.
  if (m.term != term_ || m.list_version != list_version_) send(from, join_accept());
  last_heard_s_[s] = now_s;
}

void DsctNode::on(const Drop& m, int s, int from, double now_s) {
  if (m.master != s) return;
  on_master_heard(s, m.term, from, now_s);
  if (role_ != Role::Member || master_ != s) return;
  remove_member(m.dropped);
  event(DsctEvent::Kind::MemberDropped, now_s, m.dropped);
  if (m.dropped == id_) {  // dropped while alive: join again at once
    accepted_ = false;
    next_join_s_ = now_s;
  }
}

void DsctNode::on(const MasterAnnounce& m, int s, int from, double now_s) {
  if (m.master == s) {
    // A new master replacing the one this robot follows takes over whatever its id, unless the
    // old one was heard within a heartbeat period (then the newcomer was wrong, and gives way
    // when it hears the old master); any other is weighed by on_master_heard.
    if (role_ == Role::Member && m.previous_master == master_ && master_ != s &&
        now_s - last_master_s_ > cfg_.heartbeat_period_s + kEps) {
      follow(s, now_s, true);
      term_ = m.term;
    } else {
      on_master_heard(s, m.term, from, now_s);
    }
    return;
  }
  // Our master stepped down and names the master its star merges into.
  if (role_ != Role::Member || master_ != s) return;
  if (m.master == id_) {
    become_master(now_s, s);
  } else {
    follow(m.master, now_s, false);
  }
}

std::vector<Outgoing> DsctNode::step(double now_s) {
  const double timeout = cfg_.timeout_s();
  if (role_ == Role::Searching) {
    if (now_s + kEps >= next_join_s_) {
      send(-1, JoinRequest{static_cast<std::uint16_t>(address_)});
      next_join_s_ = now_s + cfg_.join_retry_s;
    }
    std::erase_if(last_heard_s_,
                  [&](const auto& kv) { return now_s - kv.second > timeout + kEps; });
    const bool smaller_searching = !last_heard_s_.empty() && last_heard_s_.begin()->first < id_;
    if (now_s - search_since_s_ + kEps >= timeout && !smaller_searching) become_master(now_s, -1);
  }
  if (role_ == Role::Member) {
    if (now_s - last_master_s_ > timeout + kEps) elect(now_s);
  }
  if (role_ == Role::Member) {
    const int to = address_of(master_);
    if (!accepted_ && now_s + kEps >= next_join_s_) {
      send(to, JoinRequest{static_cast<std::uint16_t>(address_)});
      next_join_s_ = now_s + cfg_.join_retry_s;
    }
    if (now_s + kEps >= next_heartbeat_s_) {
      send(to, Heartbeat{list_term_, static_cast<std::uint16_t>(master_), list_version_});
      next_heartbeat_s_ = now_s + cfg_.heartbeat_period_s;
    }
  } else if (role_ == Role::Master) {
    bool changed = false;
    for (auto it = last_heard_s_.begin(); it != last_heard_s_.end();) {
      if (now_s - it->second > timeout + kEps) {
        const int gone = it->first;
        ++it;
        remove_member(gone);
        event(DsctEvent::Kind::MemberDropped, now_s, gone);
        send(-1, Drop{term_, static_cast<std::uint16_t>(id_), static_cast<std::uint16_t>(gone)});
        changed = true;
      } else {
        ++it;
      }
    }
    if (changed) {
      ++list_version_;
      send(-1, member_list());
    }
    if (now_s + kEps >= next_heartbeat_s_) {
      send(-1, Heartbeat{term_, static_cast<std::uint16_t>(id_), list_version_});
      next_heartbeat_s_ = now_s + cfg_.heartbeat_period_s;
    }
  }
  return std::exchange(out_, {});
}

}  // namespace swarmmap::team
