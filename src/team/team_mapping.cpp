#include "team/team_mapping.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "mapping/grid_merge.hpp"
#include "team/fusion.hpp"

namespace swarmmap::team {

TeamMapping::TeamMapping(Transport& transport, int id, std::vector<Vec2> start_offsets,
                         TeamMappingConfig config, double start_s)
    : link_(transport, id, config.dsct, start_s),
      id_(id),
      offsets_(std::move(start_offsets)),
      cfg_(config),
      own_tx_(transport.packet_bytes(), config.resend_s, config.share_period_s),
      fused_tx_(transport.packet_bytes(), config.resend_s),
      rx_(config.grid),
      fused_(config.grid),
      next_fuse_s_(start_s) {
  if (cfg_.align_confirmations < 1) throw Error("team mapping: align_confirmations must be >= 1");
  if (cfg_.unknown_start_poses) aligner_.emplace(cfg_.alignment);
  if (cfg_.mlif) body_.emplace(cfg_.mlif_config);
}

std::optional<Pose2> TeamMapping::frame_of(int id) const {
  if (cfg_.unknown_start_poses) {
    if (id == id_) return Pose2();
    const auto it = aligned_.find(id);
    if (it == aligned_.end()) return std::nullopt;
    return it->second;
  }
  const Vec2 o = id >= 0 && id < static_cast<int>(offsets_.size()) ? offsets_[id] : Vec2{};
  return Pose2(o.x, o.y, 0.0);
}

void TeamMapping::remember_position(int id, double now_s, Vec2 p) {
  auto& t = trail_[id];
  t.emplace_back(now_s, p);
  while (!t.empty() && t.front().first < now_s - cfg_.body_trail_s) t.pop_front();
}

int TeamMapping::address_of(int id) const {
  for (const Member& m : link_.node().members())
    if (m.id == id) return m.address;
  return -1;
}

void TeamMapping::send_fragments(int to_address, std::vector<MapFragment> fragments) {
  for (MapFragment& f : fragments)
    if (link_.send(to_address, std::move(f))) ++stats_.fragments_sent;
}

const mapping::OccupancyGrid* TeamMapping::fused() const {
  if (link_.node().role() == Role::Master) return have_fused_ ? &fused_ : nullptr;
  if (const int m = link_.node().master(); m >= 0 && m != id_) return rx_.replica(m);
  return nullptr;
}

void TeamMapping::step(double now_s, const mapping::OccupancyGrid& own) {
  step(now_s, own, std::nullopt);
}

void TeamMapping::step(double now_s, const mapping::OccupancyGrid& own,
                       std::optional<Vec2> own_position) {
  link_.step(now_s);
  for (const DsctEvent& e : link_.node().take_events()) {
    if (e.kind == DsctEvent::Kind::BecameMaster) {
      // The last fused grid this robot received from the master it replaces (or from whichever
      // master it followed last) becomes the base the new fusion keeps.
      const int from = e.other >= 0 ? e.other : last_master_;
      if (const mapping::OccupancyGrid* g = from >= 0 ? rx_.replica(from) : nullptr) {
        inherited_ = *g;
        sums_.reset();
        stats_.inherited_known_cells = g->known_cells();
        if (cfg_.unknown_start_poses) align_inherited(own, from, now_s);
      }
      // The old master's placements were in its frame, not this robot's.
      aligned_.clear();
      next_align_s_.clear();
      pending_.clear();
      next_fuse_s_ = now_s;
    }
    if (e.kind == DsctEvent::Kind::MemberDropped) {
      fused_tx_.forget(e.other);
      if (cfg_.mlif && link_.node().role() == Role::Master) departed_[e.other] = now_s;
    }
    if (e.kind == DsctEvent::Kind::MemberJoined) departed_.erase(e.other);
    if (e.kind == DsctEvent::Kind::BecameMaster) departed_.clear();
    events_.push_back(e);
  }
  const DsctNode& node = link_.node();
  const bool master = node.role() == Role::Master;
  if (!master && node.master() >= 0 && node.master() != id_) last_master_ = node.master();

  for (const Received& r : link_.take_packets()) {
    const int sender = r.packet.sender;
    if (const auto* f = std::get_if<MapFragment>(&r.packet.payload)) {
      // As master: a member's grid. As member: the master's fused grid only.
      if (!master && sender != node.master()) continue;
      if (master && !std::any_of(node.members().begin(), node.members().end(),
                                 [&](const Member& m) { return m.id == sender; }))
        continue;
      if (const std::optional<Ack> ack = rx_.on_fragment(sender, *f, now_s))
        link_.send(r.from, *ack);
    } else if (const auto* pr = std::get_if<PoseReport>(&r.packet.payload)) {
      if (master && cfg_.mlif) remember_position(sender, now_s, {pr->x_mm * 1e-3, pr->y_mm * 1e-3});
    } else if (const auto* a = std::get_if<Ack>(&r.packet.payload)) {
      if (a->of != PacketType::MapFragment) continue;
      if (master)
        fused_tx_.on_ack(sender, *a);
      else if (sender == node.master())
        own_tx_.on_ack(sender, *a);
    } else {
      other_.push_back(r);
    }
  }

  if (cfg_.mlif && own_position && now_s >= next_pose_s_) {
    next_pose_s_ = now_s + cfg_.pose_period_s;
    if (master) {
      remember_position(id_, now_s, *own_position);
    } else if (node.accepted() && node.master() >= 0 && node.master() != id_) {
      const int to = address_of(node.master());
      if (to >= 0 &&
          link_.send(to, PoseReport{static_cast<std::int32_t>(std::lround(own_position->x * 1e3)),
                                    static_cast<std::int32_t>(std::lround(own_position->y * 1e3))}))
        ++stats_.pose_reports_sent;
    }
  }
  if (master) {
    if (now_s >= next_fuse_s_) {
      fuse(own, now_s);
      next_fuse_s_ = now_s + cfg_.fuse_period_s;
    }
    if (have_fused_)
      for (const Member& m : node.members())
        if (m.id != id_) send_fragments(m.address, fused_tx_.due(m.id, fused_, now_s));
  } else if (node.accepted() && node.master() >= 0 && node.master() != id_) {
    const int to = address_of(node.master());
    if (to >= 0) send_fragments(to, own_tx_.due(node.master(), own, now_s));
  }
}

void TeamMapping::align_inherited(const mapping::OccupancyGrid& own, int from, double now_s) {
  // The inherited grid is in the old master's frame: place it in this robot's, or drop it.
  const mapping::MapAlignment r = aligner_->align(own, *inherited_);
  ++stats_.alignments;
  merge_events_.push_back(
      {now_s, from, true, r.accepted, r.omega, r.b_to_a, r.overlap_cells, r.reason});
  if (!r.accepted) {
    inherited_.reset();
    sums_.reset();
    return;
  }
  ++stats_.alignments_accepted;
  inherited_ = fuse_log_odds({{&*inherited_, inherited_->window(), r.b_to_a}}, cfg_.grid);
}

void TeamMapping::align_members(const mapping::OccupancyGrid& own, double now_s) {
  // Against the fused grid (own and every member placed so far: the more the master knows, the
  // larger the overlap), or the master's own grid before the first fusion.
  const mapping::OccupancyGrid& base = have_fused_ ? fused_ : own;
  for (const Member& m : link_.node().members()) {
    if (m.id == id_ || aligned_.count(m.id)) continue;
    const mapping::OccupancyGrid* g = rx_.replica(m.id);
    if (g == nullptr) continue;
    const auto next = next_align_s_.find(m.id);
    if (next != next_align_s_.end() && now_s < next->second) continue;
    mapping::MapAlignment r = aligner_->align(base, *g);
    ++stats_.alignments;
    if (r.accepted && cfg_.align_confirmations > 1) {
      // Successive passing placements must agree: the previous one is compared with this one.
      const auto p = pending_.find(m.id);
      int agreeing = 1;
      if (p != pending_.end()) {
        const double d = (r.b_to_a.position - p->second.first.position).norm();
        const double dyaw = std::abs(wrap_angle(r.b_to_a.yaw - p->second.first.yaw));
        if (d <= cfg_.alignment.distinct_m && dyaw <= cfg_.alignment.distinct_rad)
          agreeing = p->second.second + 1;
        else
          r.reason = fmt::format(
              "unconfirmed: {:.2f} m and {:.1f} deg from the previous attempt's placement", d,
              rad2deg(dyaw));
      }
      pending_[m.id] = {r.b_to_a, agreeing};
      if (agreeing < cfg_.align_confirmations) {
        if (r.reason.empty())
          r.reason = fmt::format("unconfirmed: {} of {} successive attempts agree", agreeing,
                                 cfg_.align_confirmations);
        r.accepted = false;
      }
    } else if (!r.accepted) {
      pending_.erase(m.id);  // successive: a failed attempt breaks the chain
    }
    merge_events_.push_back(
        {now_s, m.id, false, r.accepted, r.omega, r.b_to_a, r.overlap_cells, r.reason});
    if (r.accepted) {
      pending_.erase(m.id);
      ++stats_.alignments_accepted;
      aligned_[m.id] = r.b_to_a;
    } else {
      next_align_s_[m.id] = now_s + cfg_.align_retry_s;
    }
  }
}

void TeamMapping::filter(mapping::OccupancyGrid& live,
                         const std::vector<mapping::GridInFrame>& grids,
                         const std::vector<int>& ids, double now_s) {
  const MlifConfig& mc = cfg_.mlif_config;
  // (a) Departed robots' own cells fade.
  std::uint32_t departed = 0;
  std::vector<double> since(ids.size(), 0.0);
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (const auto it = departed_.find(ids[i]); it != departed_.end()) {
      departed |= 1u << i;
      since[i] = now_s - it->second;
    }
  if (departed != 0) {
    const mapping::CellBox box = live.window();
    const Grid<std::uint32_t> mask = source_mask(grids, box, cfg_.grid.cell_m);
    stats_.mlif_aged_cells += age_out_departed(live, mask, box, departed, since, mc);
  }
  // (b) Bodies: every robot's recent positions, in the fused frame.
  std::vector<Vec2> bodies;
  for (auto& [id, trail] : trail_) {
    while (!trail.empty() && trail.front().first < now_s - cfg_.body_trail_s) trail.pop_front();
    if (departed_.count(id)) continue;
    const std::optional<Pose2> f = frame_of(id);
    if (!f) continue;
    for (const auto& [t, p] : trail) bodies.push_back(f->transform(p));
  }
  body_->observe(live, bodies);
  stats_.mlif_body_cells += body_->apply(live);
  // (c) Specks.
  if (mc.min_speck_cells > 1) stats_.mlif_speck_cells += remove_specks(live, mc);
}

void TeamMapping::fuse(const mapping::OccupancyGrid& own, double now_s) {
  if (cfg_.unknown_start_poses) align_members(own, now_s);
  // A departed member stays in the fusion (MLIF ages its cells out) for age_out_s.
  for (auto it = departed_.begin(); it != departed_.end();)
    it = now_s - it->second > cfg_.mlif_config.age_out_s ? departed_.erase(it) : std::next(it);
  std::vector<mapping::GridInFrame> grids;
  std::vector<int> ids;
  const auto add = [&](const mapping::OccupancyGrid& g, int id) {
    if (const std::optional<Pose2> f = frame_of(id)) {
      grids.push_back({&g, g.window(), *f});
      ids.push_back(id);
    }
  };
  add(own, id_);
  for (const Member& m : link_.node().members())
    if (m.id != id_)
      if (const mapping::OccupancyGrid* g = rx_.replica(m.id)) add(*g, m.id);
  for (const auto& [id, t] : departed_)
    if (const mapping::OccupancyGrid* g = rx_.replica(id); g && ids.size() < 32) add(*g, id);
  if (!cfg_.mlif) {
    // Without MLIF the fused grid is the clamped sums alone: kept between fusions and updated
    // where a grid changed (FusionSums), the same cells as fuse_log_odds from scratch.
    const mapping::CellBox touched = sums_.update(grids, ids, cfg_.grid);
    const bool inherits = inherited_ && !inherited_->window().empty();
    if (sums_.nonzero_cells() == 0 && fused_.window().empty() && !inherits) return;
    mapping::CellBox box = touched;
    if (sums_.full()) {
      box = sums_.box().united(fused_.window());
      if (inherited_) box = box.united(inherited_->window());
    }
    have_fused_ = true;
    ++stats_.fusions;
    if (box.empty()) return;
    Grid<std::int16_t> diff(box.x1 - box.x0, box.y1 - box.y0, 0);
    bool changed = false;
    for (int y = box.y0; y < box.y1; ++y)
      for (int x = box.x0; x < box.x1; ++x) {
        int v = sums_.log_odds(x, y);
        if (v == 0 && inherited_) v = inherited_->log_odds(x, y);
        const int d = v - fused_.log_odds(x, y);
        if (d != 0) changed = true;
        diff(x - box.x0, y - box.y0) = static_cast<std::int16_t>(d);
      }
    if (changed) fused_.add_log_odds(box.x0, box.y0, diff);
    return;
  }
  mapping::OccupancyGrid live = fuse_log_odds(grids, cfg_.grid);
  if (cfg_.mlif) filter(live, grids, ids, now_s);
  // The persistent fused grid takes the differences only, so its version moves on just where
  // cells changed and the members get small deltas.
  mapping::CellBox box = live.window().united(fused_.window());
  if (inherited_) box = box.united(inherited_->window());
  if (box.empty()) return;
  Grid<std::int16_t> diff(box.x1 - box.x0, box.y1 - box.y0, 0);
  bool changed = false;
  for (int y = box.y0; y < box.y1; ++y)
    for (int x = box.x0; x < box.x1; ++x) {
      int v = live.log_odds(x, y);
      if (v == 0 && inherited_) v = inherited_->log_odds(x, y);
      const int d = v - fused_.log_odds(x, y);
      if (d != 0) changed = true;
      diff(x - box.x0, y - box.y0) = static_cast<std::int16_t>(d);
    }
  have_fused_ = true;
  ++stats_.fusions;
  if (changed) fused_.add_log_odds(box.x0, box.y0, diff);
}

}  // namespace swarmmap::team
