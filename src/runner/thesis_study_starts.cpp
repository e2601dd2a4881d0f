#include "runner/thesis_study_starts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/angle.hpp"
#include "core/error.hpp"
#include "core/rng.hpp"

namespace swarmmap::runner {

bool StartBox::contains(const Pose2& p) const {
  // 1e-9: the sample's own rounding at the box's faces.
  constexpr double eps = 1e-9;
  return std::abs(p.x() - nominal.x()) <= half_x_m + eps &&
         std::abs(p.y() - nominal.y()) <= half_y_m + eps &&
         std::abs(wrap_angle(p.yaw - nominal.yaw)) <= half_yaw_rad + eps;
}

StartBox section6_start_box(const world::World& world) {
  const world::StartSet* s = world.find_start("section6");
  if (!s || s->poses.size() != 1)
    throw Error(world.source_path, 0,
                fmt::format("world '{}' has no one-pose start named section6 (the thesis's "
                            "section-6 start)",
                            world.name));
  return {s->poses[0], kSection6HalfXY_m, kSection6HalfXY_m, deg2rad(kSection6HalfYaw_deg)};
}

std::vector<Pose2> sample_starts(const StartBox& box, int n, std::uint64_t seed,
                                 const sim::StaticGeometry& geometry, double body_radius_m) {
  if (n < 1) throw Error(fmt::format("sample_starts: {} starts asked for (at least 1)", n));
  Rng rng = Rng::stream(seed, "thesis-study/starts");
  // One seeded permutation of the n strata per dimension (Fisher-Yates).
  std::array<std::vector<int>, 3> strata;
  for (auto& perm : strata) {
    perm.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) perm[i] = i;
    for (int i = n - 1; i > 0; --i)
      std::swap(perm[i], perm[rng.below(static_cast<std::uint64_t>(i) + 1)]);
  }
  const std::array<double, 3> half{box.half_x_m, box.half_y_m, box.half_yaw_rad};
  const std::array<double, 3> mid{box.nominal.x(), box.nominal.y(), box.nominal.yaw};
  // u in [0, 1) of the box's width in each dimension.
  auto pose_at = [&](const std::array<double, 3>& u) {
    return Pose2(mid[0] + (2 * u[0] - 1) * half[0], mid[1] + (2 * u[1] - 1) * half[1],
                 wrap_angle(mid[2] + (2 * u[2] - 1) * half[2]));
  };
  auto free = [&](const Pose2& p) {
    return !geometry.overlapping_obstacle(p.position, body_radius_m + kStartClearance_m);
  };
  std::vector<Pose2> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::array<double, 3> u{};
    for (int d = 0; d < 3; ++d) u[d] = (strata[d][i] + rng.uniform()) / n;
    Pose2 p = pose_at(u);
    int tries = 0;
    while (!free(p)) {
      if (++tries > 10000)
        throw Error(fmt::format(
            "sample_starts: no free place for a body of radius {} m (+ {} m) in 10,000 draws "
            "in the box ({}, {}) +- ({}, {}) m",
            body_radius_m, kStartClearance_m, mid[0], mid[1], half[0], half[1]));
      for (double& x : u) x = rng.uniform();
      p = pose_at(u);
    }
    out.push_back(p);
  }
  return out;
}

std::vector<StartOutcome> start_outcomes(const std::vector<StartRun>& runs) {
  std::vector<StartOutcome> out;
  for (const StartRun& r : runs) {
    std::vector<std::string> sections;
    for (const auto& e : r.ours.sections_entered) sections.push_back(e.section);
    const bool crashed = r.ours.crashes > 0, grazed = r.ours.grazes > 0;
    auto it = std::find_if(out.begin(), out.end(), [&](const StartOutcome& o) {
      return o.sections == sections && o.crashed == crashed && o.grazed == grazed &&
             o.within_bound == r.within_bound;
    });
    const double err = r.ours.thesis_error_pct_max;
    if (it == out.end()) {
      StartOutcome o;
      o.sections = sections;
      o.crashed = crashed;
      o.grazed = grazed;
      o.within_bound = r.within_bound;
      o.matches = r.matches;
      o.collisions_min = o.collisions_max = r.ours.collisions;
      o.error_min_pct = o.error_max_pct = err;
      out.push_back(o);
      it = out.end() - 1;
    }
    ++it->runs;
    it->collisions_min = std::min(it->collisions_min, r.ours.collisions);
    it->collisions_max = std::max(it->collisions_max, r.ours.collisions);
    it->grazes += r.ours.grazes;
    it->crashes += r.ours.crashes;
    it->error_min_pct = std::min(it->error_min_pct, err);
    it->error_max_pct = std::max(it->error_max_pct, err);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const StartOutcome& a, const StartOutcome& b) { return a.runs > b.runs; });
  return out;
}

}  // namespace swarmmap::runner
