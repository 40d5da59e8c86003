#include "ompl_dqn/learning/WindowSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

WindowSearchScorer::WindowSearchScorer(int radius, double visitedPenalty)
    : radius_(radius), side_(2 * radius + 1), penalty_(visitedPenalty) {
  if (radius < 1 || radius > 32) throw std::invalid_argument("radius must be in [1, 32]");
  if (!(visitedPenalty >= 0.0) || !std::isfinite(visitedPenalty))
    throw std::invalid_argument("visited_penalty must be >= 0");
  const std::size_t n = static_cast<std::size_t>(side_) * side_;
  cost_.resize(n);
  free_.resize(n);
  closed_.resize(n);
  heap_.reserve(8 * n);
}

void WindowSearchScorer::operator()(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                    const std::vector<std::uint16_t>& visits, float scores[kActions]) {
  // One multi-source Dijkstra backwards from the targets (each starting at its octile distance to the goal)
  // gives every window cell's least cost-to-target; a move scores its step, its target cell's penalty and
  // that cell's cost-to-target. The best move is then the first move of the best in-window path.
  const int r = radius_, side = side_;
  const auto cellOf = [&](int k) { return maps::Cell{agent.x + k % side - r, agent.y + k / side - r}; };
  const auto penalty = [&](int k) {
    const maps::Cell c = cellOf(k);
    return penalty_ * visits[grid.index(c.x, c.y)];
  };
  const auto cmp = [](const Entry& a, const Entry& b) { return a.cost > b.cost; };
  heap_.clear();
  for (int k = 0; k < side * side; ++k) {
    const maps::Cell c = cellOf(k);
    free_[k] = grid.isFree(c);
    cost_[k] = kInf;
    closed_[k] = 0;
    const int u = k % side, v = k / side;
    const bool border = u == 0 || v == 0 || u == side - 1 || v == side - 1;
    if (free_[k] && (border || c == goal)) {
      cost_[k] = c == goal ? 0.0 : maps::octileDistance(c, goal);
      heap_.push_back({cost_[k], k});
    }
  }
  std::make_heap(heap_.begin(), heap_.end(), cmp);
  // The step between window cells k and k + move a, or infinity when it leaves the window or collides.
  const auto step = [&](int k, int a) {
    const int u = k % side, v = k / side, nu = u + maps::kMoveDx[a], nv = v + maps::kMoveDy[a];
    if (nu < 0 || nv < 0 || nu >= side || nv >= side || !free_[nv * side + nu]) return kInf;
    if (maps::kMoveDx[a] == 0 || maps::kMoveDy[a] == 0) return 1.0;
    return free_[v * side + nu] && free_[nv * side + u] ? maps::kSqrt2 : kInf;  // no corner cutting
  };
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const Entry e = heap_.back();
    heap_.pop_back();
    if (closed_[e.index]) continue;
    closed_[e.index] = 1;
    const double entering = penalty(e.index);  // paid by a path that moves into this cell
    for (int a = 0; a < kActions; ++a) {
      const double d = step(e.index, a);
      if (d == kInf) continue;
      const int n = e.index + maps::kMoveDx[a] + maps::kMoveDy[a] * side;
      if (closed_[n] || e.cost + d + entering >= cost_[n]) continue;
      cost_[n] = e.cost + d + entering;
      heap_.push_back({cost_[n], n});
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    }
  }
  const int centre = r * side + r;
  for (int a = 0; a < kActions; ++a) {
    const double d = step(centre, a);
    const int n = centre + maps::kMoveDx[a] + maps::kMoveDy[a] * side;
    scores[a] = d == kInf ? -std::numeric_limits<float>::infinity()
                          : static_cast<float>(-(d + penalty(n) + cost_[n]));
  }
}

}  // namespace ompl_dqn::learning
