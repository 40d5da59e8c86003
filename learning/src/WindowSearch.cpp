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
  // Window-local arrays with a blocked one-cell frame, so that neighbours need no bounds checks.
  const std::size_t n = static_cast<std::size_t>(side_ + 2) * (side_ + 2);
  cost_.assign(n, kInf);
  entering_.assign(n, 0.0);
  free_.assign(n, 0);
  closed_.assign(n, 0);
  heap_.reserve(8 * n);
}

void WindowSearchScorer::operator()(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                    const std::vector<std::uint16_t>& visits, float scores[kActions]) {
  // One multi-source Dijkstra backwards from the targets (each starting at its octile distance to the goal)
  // gives every window cell's least cost-to-target; a move scores its step, its target cell's penalty and
  // that cell's cost-to-target. The best move is then the first move of the best in-window path.
  const int r = radius_, side = side_, ps = side + 2;
  const auto cmp = [](const Entry& a, const Entry& b) { return a.cost > b.cost; };
  heap_.clear();
  for (int v = 0; v < side; ++v)
    for (int u = 0; u < side; ++u) {
      const int k = (u + 1) + (v + 1) * ps;
      const maps::Cell c{agent.x + u - r, agent.y + v - r};
      free_[k] = grid.isFree(c);
      cost_[k] = kInf;
      closed_[k] = 0;
      if (!free_[k]) continue;
      entering_[k] = penalty_ * visits[grid.index(c.x, c.y)];
      const bool border = u == 0 || v == 0 || u == side - 1 || v == side - 1;
      if (border || c == goal) {
        cost_[k] = c == goal ? 0.0 : maps::octileDistance(c, goal);
        heap_.push_back({cost_[k], k});
      }
    }
  std::make_heap(heap_.begin(), heap_.end(), cmp);
  int offset[kActions];
  for (int a = 0; a < kActions; ++a) offset[a] = maps::kMoveDx[a] + maps::kMoveDy[a] * ps;
  // The step from window cell k by move a, or infinity when it leaves the window or collides.
  const auto step = [&](int k, int a) {
    if (!free_[k + offset[a]]) return kInf;
    if (!(a & 1)) return 1.0;  // N, E, S, W
    return free_[k + maps::kMoveDx[a]] && free_[k + maps::kMoveDy[a] * ps] ? maps::kSqrt2 : kInf;  // corner
  };
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const Entry e = heap_.back();
    heap_.pop_back();
    if (closed_[e.index]) continue;
    closed_[e.index] = 1;
    const double base = e.cost + entering_[e.index];  // a path that moves into this cell pays its penalty
    for (int a = 0; a < kActions; ++a) {
      const int n = e.index + offset[a];
      if (closed_[n]) continue;
      const double d = step(e.index, a);
      if (d == kInf || base + d >= cost_[n]) continue;
      cost_[n] = base + d;
      heap_.push_back({cost_[n], n});
      std::push_heap(heap_.begin(), heap_.end(), cmp);
    }
  }
  const int centre = (r + 1) + (r + 1) * ps;
  for (int a = 0; a < kActions; ++a) {
    const double d = step(centre, a);
    const int n = centre + offset[a];
    scores[a] = d == kInf ? -std::numeric_limits<float>::infinity()
                          : static_cast<float>(-(d + entering_[n] + cost_[n]));
  }
}

}  // namespace ompl_dqn::learning
