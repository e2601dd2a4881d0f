// DSCT, the self-organising star of Lu et al. 2021 (FACTS.md, theory item 9), as one state machine
// per robot: no node outside the robots, no shared memory, only packets (team/packet.hpp). A
// DsctNode is driven by time (step) and by the packets it receives (receive); what it wants to
// send it queues, and step() hands it out. docs/team.md describes the protocol; in short:
// - a robot starts Searching: it broadcasts join requests; it follows the first master it hears
//   (join request to it, accepted with the member list); heard by nobody smaller for one timeout,
//   it becomes master itself;
// - the master broadcasts heartbeats; members send theirs to the master; the master drops a
//   member silent for one timeout (missed_heartbeats periods) and announces the drop to all;
// - a member whose master is silent for one timeout drops it and elects, without messages, the
//   smallest id of its last member list: that robot announces itself master (and inherits the
//   last fused map: the BecameMaster event, the hook for map fusion); the others follow it, and
//   drop it in turn when it stays silent for a timeout;
// - two masters that hear each other (a partition that heals) merge: the larger id steps down,
//   tells its members the smaller master, and everyone joins that one.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "core/config_table.hpp"
#include "team/packet.hpp"

namespace swarmmap::team {

struct DsctConfig {
  double heartbeat_period_s = 0.5;  ///< heartbeats (master and members) this often
  int missed_heartbeats = 3;        ///< silent this many periods: dropped (the timeout)
  double join_retry_s = 1.0;        ///< an unanswered join request is repeated this often
  /// The timeout: silence longer than this drops a member or the master (s).
  double timeout_s() const { return heartbeat_period_s * missed_heartbeats; }
};

/// The protocol's settings as one table (keys, ranges, meanings) for scenarios and docs.
const ConfigTable<DsctConfig>& dsct_config_table();

enum class Role { Searching, Member, Master };
const char* role_name(Role r);

struct DsctEvent {
  enum class Kind {
    BecameMaster,   ///< this robot is master now (other: the master it replaces, -1 none)
    Joined,         ///< accepted by master `other`
    MemberJoined,   ///< (master) robot `other` joined
    MemberDropped,  ///< robot `other` was dropped (by this master, or announced by ours)
    MasterLost,     ///< master `other` fell silent for a timeout
    MasterChanged,  ///< this robot follows master `other` now
    SteppedDown,    ///< this master gave way to master `other` (smaller id)
  };
  Kind kind;
  double time_s;
  int other;
  std::uint32_t term;
  bool operator==(const DsctEvent&) const = default;
};
const char* event_name(DsctEvent::Kind k);

/// A packet to send: to an address, or to all (Transport::kBroadcast).
struct Outgoing {
  int to = -1;
  Payload payload;
};

class DsctNode {
 public:
  /// Robot `id` (its rank in elections: smallest wins) at transport `address`, started at start_s.
  DsctNode(int id, int address, DsctConfig config, double start_s);

  /// A decoded packet from transport address `from_address` (the packet's sender is its id).
  void receive(const Packet& p, int from_address, double now_s);
  /// Time-driven work at now_s (heartbeats, retries, timeouts); returns everything to send since
  /// the last call, replies to received packets included, in order.
  std::vector<Outgoing> step(double now_s);
  /// The events since the last call, in order.
  std::vector<DsctEvent> take_events();

  int id() const { return id_; }
  Role role() const { return role_; }
  /// The master this robot follows (itself when master); -1 while searching.
  int master() const { return master_; }
  std::uint32_t term() const { return term_; }
  /// The star as this robot knows it: the master's own list, or the last one a member received.
  const std::vector<Member>& members() const { return members_; }
  std::vector<int> member_ids() const;
  /// A member accepted by its master (in the master's last list); the master itself.
  bool accepted() const { return role_ == Role::Master || accepted_; }

 private:
  // One handler per packet type: s = the sender's id, from = its transport address.
  void on(const JoinRequest& m, int s, int from, double now_s);
  void on(const JoinAccept& m, int s, int from, double now_s);
  void on(const Heartbeat& m, int s, int from, double now_s);
  void on(const MemberList& m, int s, int from, double now_s);
  void on(const Drop& m, int s, int from, double now_s);
  void on(const MasterAnnounce& m, int s, int from, double now_s);
  void on(const MapFragment&, int, int, double) {}  // the map layer's (TeamLink routes them)
  void on(const Ack&, int, int, double) {}
  void on(const FrontierReport&, int, int, double) {}  // the exploration layer's
  void on(const FrontierAssignment&, int, int, double) {}
  void on(const PoseReport&, int, int, double) {}  // the map layer's (MLIF body layer)
  void on_master_heard(int master, std::uint32_t term, int address, double now_s);
  void follow(int master, double now_s, bool confirmed);
  void become_master(double now_s, int previous);
  void elect(double now_s);
  void send(int to, Payload p) { out_.push_back({to, std::move(p)}); }
  void event(DsctEvent::Kind k, double t, int other) { events_.push_back({k, t, other, term_}); }
  void add_member(int id, int address);
  void remove_member(int id);
  bool has_member(int id) const;
  int address_of(int id) const;
  MemberList member_list() const;
  JoinAccept join_accept() const;

  int id_;
  int address_;
  DsctConfig cfg_;
  Role role_ = Role::Searching;
  int master_ = -1;
  bool master_confirmed_ = false;  ///< heard master_ as master since following it
  bool accepted_ = false;
  std::uint32_t term_ = 0;
  std::uint16_t list_version_ = 0;      ///< master: its list's version; member: the copy's
  std::uint32_t list_term_ = 0;         ///< member: the term of its copy (0: none yet)
  std::vector<Member> members_;         ///< by id
  std::map<int, double> last_heard_s_;  ///< master: its members; searching: searchers
  std::map<int, int> addresses_;        ///< id -> address, from every packet received
  double search_since_s_;
  double last_master_s_ = 0.0;
  double next_heartbeat_s_ = 0.0;
  double next_join_s_ = 0.0;
  std::vector<Outgoing> out_;
  std::vector<DsctEvent> events_;
};

}  // namespace swarmmap::team
