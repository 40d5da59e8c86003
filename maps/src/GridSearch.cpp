#include "ompl_dqn/maps/GridSearch.h"

#include <algorithm>
#include <limits>

namespace ompl_dqn::maps {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMoveCost[8] = {1.0, kSqrt2, 1.0, kSqrt2, 1.0, kSqrt2, 1.0, kSqrt2};
}  // namespace

bool moveAllowed(const OccupancyGrid& grid, Cell from, int dx, int dy) {
  if (!grid.isFree(from.x + dx, from.y + dy)) return false;
  if (dx != 0 && dy != 0) return grid.isFree(from.x + dx, from.y) && grid.isFree(from.x, from.y + dy);
  return true;
}

void GridSearch::reset(std::size_t n) {
  if (g_.size() != n) {
    g_.assign(n, kInf);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    closed_.assign(n, 0);
    current_ = 0;
  }
  if (++current_ == 0) {  // stamp wrapped: clear once every 2^32 searches
    std::fill(stamp_.begin(), stamp_.end(), 0);
    current_ = 1;
  }
  heap_.clear();
}

SearchResult GridSearch::run(const OccupancyGrid& grid, Cell start, Cell goal, bool toAll, double weight,
                             const StopFn& stop) {
  SearchResult result;
  if (!grid.isFree(start)) {
    result.status = SearchStatus::InvalidStart;
    return result;
  }
  if (!toAll && !grid.isFree(goal)) {
    result.status = SearchStatus::InvalidGoal;
    return result;
  }
  const int w = grid.width();
  reset(grid.size());
  const CellState* cells = grid.cells().data();
  const auto h = [&](int i) { return toAll ? 0.0 : weight * octileDistance(grid.cellOf(i), goal); };
  const auto cmp = [](const Entry& a, const Entry& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); };
  const auto touch = [&](int i) {
    if (stamp_[i] != current_) {
      stamp_[i] = current_;
      g_[i] = kInf;
      parent_[i] = -1;
      closed_[i] = 0;
    }
  };

  const int s = static_cast<int>(grid.index(start.x, start.y));
  const int t = toAll ? -1 : static_cast<int>(grid.index(goal.x, goal.y));
  touch(s);
  g_[s] = 0.0;
  heap_.push_back({h(s), 0.0, s});
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const Entry e = heap_.back();
    heap_.pop_back();
    if (closed_[e.index] || e.g > g_[e.index]) continue;
    closed_[e.index] = 1;
    ++result.expansions;
    if (e.index == t) break;
    if (stop && (result.expansions & 1023u) == 0 && stop()) {
      result.status = SearchStatus::Stopped;
      return result;
    }
    const int x = e.index % w, y = e.index / w;
    for (int m = 0; m < 8; ++m) {
      const int nx = x + kMoveDx[m], ny = y + kMoveDy[m];
      if (!grid.inBounds(nx, ny) || cells[grid.index(nx, ny)] != CellState::Free) continue;
      if ((m & 1) && (cells[grid.index(nx, y)] != CellState::Free || cells[grid.index(x, ny)] != CellState::Free))
        continue;
      const int n = static_cast<int>(grid.index(nx, ny));
      touch(n);
      if (closed_[n]) continue;
      const double ng = e.g + kMoveCost[m];
      if (ng < g_[n]) {
        g_[n] = ng;
        parent_[n] = e.index;
        heap_.push_back({ng + h(n), ng, n});
        std::push_heap(heap_.begin(), heap_.end(), cmp);
      }
    }
  }
  if (toAll) {
    result.status = SearchStatus::Solved;
    return result;
  }
  if (stamp_[t] != current_ || !closed_[t]) {
    result.status = SearchStatus::NoPath;
    return result;
  }
  result.status = SearchStatus::Solved;
  result.length = g_[t];
  for (int i = t; i != -1; i = parent_[i]) result.path.push_back(grid.cellOf(i));
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

SearchResult GridSearch::dijkstra(const OccupancyGrid& grid, Cell start, Cell goal, const StopFn& stop) {
  return run(grid, start, goal, false, 0.0, stop);
}

SearchResult GridSearch::astar(const OccupancyGrid& grid, Cell start, Cell goal, double weight,
                               const StopFn& stop) {
  return run(grid, start, goal, false, weight, stop);
}

std::vector<double> GridSearch::distancesFrom(const OccupancyGrid& grid, Cell source) {
  if (!grid.isFree(source)) return {};
  run(grid, source, source, true, 0.0, {});
  std::vector<double> d(grid.size(), kInf);
  for (std::size_t i = 0; i < d.size(); ++i)
    if (stamp_[i] == current_ && closed_[i]) d[i] = g_[i];
  return d;
}

SearchResult dijkstra(const OccupancyGrid& grid, Cell start, Cell goal) {
  return GridSearch().dijkstra(grid, start, goal);
}

SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal) {
  return GridSearch().astar(grid, start, goal);
}

}  // namespace ompl_dqn::maps
