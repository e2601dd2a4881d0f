#include "planning/cost_field.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmmap::planning {

bool CostField::compute(Cell start, const CostFieldOptions& options) {
  const GridMap& m = *map_;
  const std::size_t n = m.padded_size();
  // Grown only: a cell whose stamp is from an older generation reads as unreached, so a smaller
  // grid can use the front of the buffer, and a grid that changes size allocates (and faults in
  // fresh pages) only when it is larger than any before.
  if (generation_ >= 0xFFFFFFF0u) {
    node_.assign(std::max(n, node_.size()), Node{0, 0, 0});
    generation_ = 0;
  } else if (node_.size() < n) {
    node_.resize(n, Node{0, 0, 0});
  }
  generation_ += 2;
  reached_count_ = 0;
  exhausted_ = false;
  if (!m.passable(start)) return false;
  const bool eight = options.connectivity == Connectivity::Eight;
  weighted_ = m.weighted();
  // Buckets: a step costs at most sqrt2 * the largest factor, so live costs span fewer than
  // that + 2 buckets; a power of two of them makes the circular index a mask.
  const double max_step = (eight ? std::numbers::sqrt2 : 1.0) * double(m.max_cost_factor());
  std::size_t count = 4;
  while (count < static_cast<std::size_t>(std::ceil(max_step)) + 2) count *= 2;
  if (buckets_.size() != count) buckets_.assign(count, {});
  for (auto& b : buckets_) b.clear();
  const std::uint32_t s = m.index(start);
  if (eight) {
    if (m.weighted())
      run<true, true>(s, options.corner_cutting, options.bound);
    else
      run<true, false>(s, options.corner_cutting, options.bound);
  } else {
    if (m.weighted())
      run<false, true>(s, options.corner_cutting, options.bound);
    else
      run<false, false>(s, options.corner_cutting, options.bound);
  }
  return true;
}

template <bool kEight, bool kWeighted>
void CostField::run(std::uint32_t s, bool cut, double bound) {
  const GridMap& m = *map_;
  const std::uint8_t* P = m.free_cells();
  const float* F = kWeighted ? m.cost_factors().data() : nullptr;
  const std::uint32_t W = static_cast<std::uint32_t>(m.stride());
  Node* node = node_.data();
  const std::uint32_t seen = generation_, closed = generation_ + 1;
  const std::size_t mask = buckets_.size() - 1;
  std::vector<std::uint32_t>* buckets = buckets_.data();

  node[s] = {kWeighted ? std::bit_cast<std::uint64_t>(0.0) : 0u, s, seen};
  buckets[0].push_back(s);
  std::size_t pending = 1;
  std::uint64_t reached = 0;
  for (std::size_t k = 0; pending > 0; ++k) {
    if (static_cast<double>(k) > bound) break;  // every cost below k is final, and k > bound
    std::vector<std::uint32_t>& bucket = buckets[k & mask];
    // Pushes land in later buckets only (each step costs >= 1), never in this one.
    for (std::size_t j = 0; j < bucket.size(); ++j) {
      const std::uint32_t c = bucket[j];
      if (node[c].stamp == closed) continue;  // a stale entry
      node[c].stamp = closed;
      ++reached;
      const std::uint64_t pc = node[c].payload;
      const double gc = kWeighted ? std::bit_cast<double>(pc) : 0.0;
      // The same operations as GraphSearch::run, so the costs are the same doubles.
      auto relax = [&](std::uint32_t nb, bool diag) {
        double ng;
        std::uint64_t np;
        if constexpr (kWeighted) {
          ng = gc + (diag ? std::numbers::sqrt2 : 1.0) * F[nb];
          np = std::bit_cast<std::uint64_t>(ng);
        } else {
          np = pc + (diag ? 1u : std::uint64_t{1} << 32);
          ng = counts_cost(np);
        }
        Node& x = node[nb];
        // A closed neighbour costs less than k + 1 <= ng, so it never passes the test.
        if (x.stamp < seen ||
            ng < (kWeighted ? std::bit_cast<double>(x.payload) : counts_cost(x.payload))) {
          x = {np, c, seen};
          buckets[static_cast<std::size_t>(ng) & mask].push_back(nb);
          ++pending;
        }
      };
      const bool e_ = P[c + 1], w_ = P[c - 1], n_ = P[c + W], s_ = P[c - W];
      if (e_) relax(c + 1, false);
      if (w_) relax(c - 1, false);
      if (n_) relax(c + W, false);
      if (s_) relax(c - W, false);
      if constexpr (kEight) {
        if (P[c + 1 + W] && (cut || (e_ && n_))) relax(c + 1 + W, true);
        if (P[c - 1 + W] && (cut || (w_ && n_))) relax(c - 1 + W, true);
        if (P[c + 1 - W] && (cut || (e_ && s_))) relax(c + 1 - W, true);
        if (P[c - 1 - W] && (cut || (w_ && s_))) relax(c - 1 - W, true);
      }
    }
    pending -= bucket.size();
    bucket.clear();
  }
  reached_count_ = reached;
  exhausted_ = pending == 0;
}

std::vector<Cell> CostField::path_to(std::uint32_t target) const {
  std::vector<Cell> path;
  if (target >= node_.size() || !reached(target)) return path;
  for (std::uint32_t i = target;; i = node_[i].parent) {
    path.push_back(map_->cell(i));
    if (node_[i].parent == i) break;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace swarmmap::planning
