#include "planning/ant_colony_tsp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace swarmmap::planning {
namespace {

void check(const TourProblem& p) {
  const std::size_t n = p.distance.size();
  if (n == 0) throw Error("tour: no nodes");
  for (const auto& row : p.distance) {
    if (row.size() != n) throw Error("tour: the distance matrix is not square");
    for (double d : row)
      if (!(d >= 0) || !std::isfinite(d)) throw Error("tour: distances must be finite and >= 0");
  }
}

double heuristic(double d) {
  return 1.0 / std::max(d, 1e-12);
}  // (6), guarded against d = 0

}  // namespace

double tour_length(const TourProblem& p, const std::vector<int>& order) {
  double len = 0;
  for (std::size_t i = 1; i < order.size(); ++i) len += p.distance[order[i - 1]][order[i]];
  if (p.return_to_start && order.size() > 1) len += p.distance[order.back()][order.front()];
  return len;
}

Tour brute_force_tour(const TourProblem& p) {
  check(p);
  const int n = static_cast<int>(p.distance.size());
  if (n > 11) throw Error("tour: brute force is limited to 11 nodes");
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  Tour best{order, tour_length(p, order)};
  while (std::next_permutation(order.begin() + 1, order.end())) {
    const double len = tour_length(p, order);
    if (len < best.length) best = {order, len};
  }
  return best;
}

Tour ant_colony_system_tour(const TourProblem& p, const AntColonySystemParams& a) {
  check(p);
  if (a.ants < 1 || a.iterations < 1) throw Error("acs: ants and iterations must be >= 1");
  if (!(a.q0 >= 0 && a.q0 <= 1) || !(a.rho >= 0 && a.rho <= 1) || !(a.xi >= 0 && a.xi <= 1))
    throw Error("acs: q0, rho and xi must be in [0, 1]");
  if (!(a.alpha >= 0) || !(a.beta >= 0)) throw Error("acs: alpha and beta must be >= 0");
  const int n = static_cast<int>(p.distance.size());
  if (n <= 2) {
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    return {order, tour_length(p, order)};
  }
  // tau0 = 1 / (n C_nn), C_nn from the nearest-neighbour tour.
  std::vector<int> nn{0};
  std::vector<char> used(n, 0);
  used[0] = 1;
  for (int k = 1; k < n; ++k) {
    int best = -1;
    for (int j = 0; j < n; ++j)
      if (!used[j] && (best < 0 || p.distance[nn.back()][j] < p.distance[nn.back()][best]))
        best = j;
    used[best] = 1;
    nn.push_back(best);
  }
  const double c_nn = std::max(tour_length(p, nn), 1e-12);
  const double tau0 = 1.0 / (n * c_nn);
  std::vector<std::vector<double>> tau(n, std::vector<double>(n, tau0));
  Rng rng = Rng::stream(a.seed, "planning/acs");

  Tour best{nn, tour_length(p, nn)};
  std::vector<int> order;
  std::vector<double> w(n);
  for (int it = 0; it < a.iterations; ++it) {
    for (int k = 0; k < a.ants; ++k) {
      order.assign(1, 0);
      std::fill(used.begin(), used.end(), 0);
      used[0] = 1;
      for (int step = 1; step < n; ++step) {
        const int i = order.back();
        int j = -1;
        if (rng.uniform() <= a.q0) {  // (3): exploit
          double best_v = -1;
          for (int l = 0; l < n; ++l) {
            if (used[l]) continue;
            const double v = tau[i][l] * std::pow(heuristic(p.distance[i][l]), a.beta);
            if (v > best_v) best_v = v, j = l;
          }
        } else {  // (5): biased exploration
          double total = 0;
          for (int l = 0; l < n; ++l) {
            w[l] = used[l] ? 0.0
                           : std::pow(tau[i][l], a.alpha) *
                                 std::pow(heuristic(p.distance[i][l]), a.beta);
            total += w[l];
          }
          double pick = rng.uniform() * total;
          for (int l = 0; l < n; ++l) {
            if (used[l]) continue;
            j = l;
            if (pick < w[l]) break;
            pick -= w[l];
          }
        }
        // (7): local update on the edge just crossed (both directions: symmetric pheromone).
        tau[i][j] = (1 - a.rho) * tau[i][j] + a.rho * tau0;
        tau[j][i] = tau[i][j];
        used[j] = 1;
        order.push_back(j);
      }
      if (p.return_to_start) {
        const int i = order.back();
        tau[i][0] = (1 - a.rho) * tau[i][0] + a.rho * tau0;
        tau[0][i] = tau[i][0];
      }
      const double len = tour_length(p, order);
      if (len < best.length) best = {order, len};
    }
    // (8), (9): global update on the best-so-far tour.
    const double deposit = 1.0 / std::max(best.length, 1e-12);
    auto reinforce = [&](int i, int j) {
      tau[i][j] = (1 - a.xi) * tau[i][j] + a.xi * deposit;
      tau[j][i] = tau[i][j];
    };
    for (std::size_t s = 1; s < best.order.size(); ++s) reinforce(best.order[s - 1], best.order[s]);
    if (p.return_to_start) reinforce(best.order.back(), 0);
  }
  return best;
}

}  // namespace swarmmap::planning
