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

void GridSearch::reserve(const OccupancyGrid& grid) {
  // Two shapes of one padded size (20 x 30 and 30 x 20) put the border elsewhere: the layout follows the
  // shape, not the size.
  const std::size_t n = static_cast<std::size_t>(grid.width() + 2) * (grid.height() + 2);
  if (grid.width() != width_ || grid.height() != height_) {
    width_ = grid.width();
    height_ = grid.height();
    g_.assign(n, kInf);
    parent_.assign(n, -1);
    stamp_.assign(n, 0);
    closed_.assign(n, 0);
    free_.assign(n, 0);
    banded_.clear();
    bandOnly_ = true;
    current_ = 0;
  }
}

void GridSearch::reset(const OccupancyGrid& grid) {
  // The grid is copied into a passability array with a one-cell blocked border, so that neighbours need
  // no bounds checks: padded index (x + 1) + (y + 1) * (width + 2).
  const int pw = grid.width() + 2;
  reserve(grid);
  bandOnly_ = false;
  const CellState* cells = grid.cells().data();
  for (int y = 0; y < grid.height(); ++y) {
    std::uint8_t* row = free_.data() + static_cast<std::size_t>(y + 1) * pw + 1;
    const CellState* src = cells + static_cast<std::size_t>(y) * grid.width();
    for (int x = 0; x < grid.width(); ++x) row[x] = src[x] == CellState::Free;
  }
  begin();
}

void GridSearch::begin() {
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
  reset(grid);
  return search(grid, start, goal, toAll, weight, stop);
}

SearchResult GridSearch::astarWithin(const OccupancyGrid& grid, const std::vector<Cell>& corridor, int band,
                                     const StopFn& stop) {
  SearchResult result;
  if (corridor.empty() || band < 0 || !grid.isFree(corridor.front())) {
    result.status = SearchStatus::InvalidStart;
    return result;
  }
  if (!grid.isFree(corridor.back())) {
    result.status = SearchStatus::InvalidGoal;
    return result;
  }
  // Passable: the free cells of the band (the rest, border included, blocked). The previous band is
  // unmarked cell by cell; a passability array another search filled is cleared whole.
  reserve(grid);
  if (bandOnly_) {
    for (const std::int32_t k : banded_) free_[static_cast<std::size_t>(k)] = 0;
  } else {
    std::fill(free_.begin(), free_.end(), 0);
  }
  banded_.clear();
  bandOnly_ = true;
  const int pw = grid.width() + 2;
  const auto pass = [&](int x, int y) {
    if (!grid.inBounds(x, y) || !grid.isFree(x, y)) return;
    const std::size_t k = static_cast<std::size_t>(x + 1) + static_cast<std::size_t>(y + 1) * pw;
    if (!free_[k]) banded_.push_back(static_cast<std::int32_t>(k));
    free_[k] = 1;
  };
  for (std::size_t i = 0; i < corridor.size(); ++i) {
    const Cell& c = corridor[i];
    for (int y = c.y - band; y <= c.y + band; ++y)
      for (int x = c.x - band; x <= c.x + band; ++x) pass(x, y);
    if (i > 0) {  // the two cells beside a diagonal move, so that the corridor's own moves stay allowed
      pass(corridor[i - 1].x, c.y);
      pass(c.x, corridor[i - 1].y);
    }
  }
  begin();
  return search(grid, corridor.front(), corridor.back(), false, 1.0, stop);
}

SearchResult GridSearch::search(const OccupancyGrid& grid, Cell start, Cell goal, bool toAll, double weight,
                                const StopFn& stop) {
  SearchResult result;
  const int pw = grid.width() + 2;
  int offset[8];
  for (int m = 0; m < 8; ++m) offset[m] = kMoveDx[m] + kMoveDy[m] * pw;
  const auto pad = [pw](Cell c) { return (c.x + 1) + (c.y + 1) * pw; };
  const auto h = [&](int x, int y) {
    if (toAll || weight == 0.0) return 0.0;
    const int dx = std::abs(x - goal.x), dy = std::abs(y - goal.y);
    return weight * (dx < dy ? (dy - dx) + kSqrt2 * dx : (dx - dy) + kSqrt2 * dy);
  };
  const auto cmp = [](const Entry& a, const Entry& b) { return a.f > b.f; };  // min-heap on f
  const std::uint32_t now = current_;
  double* g = g_.data();
  std::int32_t* parent = parent_.data();
  std::uint32_t* stamp = stamp_.data();
  std::uint8_t* closed = closed_.data();
  const std::uint8_t* free = free_.data();

  const int s = pad(start);
  const int t = toAll ? -1 : pad(goal);
  stamp[s] = now;
  g[s] = 0.0;
  parent[s] = -1;
  closed[s] = 0;
  heap_.push_back({h(start.x, start.y), s});
  bool reached = false;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end(), cmp);
    const Entry e = heap_.back();
    heap_.pop_back();
    if (closed[e.index]) continue;  // a stale duplicate
    closed[e.index] = 1;
    ++result.expansions;
    if (e.index == t) {
      reached = true;
      break;
    }
    if (stop && (result.expansions & 1023u) == 0 && stop()) {
      result.status = SearchStatus::Stopped;
      return result;
    }
    const int x = e.index % pw - 1, y = e.index / pw - 1;
    for (int m = 0; m < 8; ++m) {
      const int n = e.index + offset[m];
      if (!free[n]) continue;
      if ((m & 1) && (!free[e.index + kMoveDx[m]] || !free[e.index + kMoveDy[m] * pw])) continue;  // corner
      if (stamp[n] != now) {
        stamp[n] = now;
        g[n] = kInf;
        closed[n] = 0;
      } else if (closed[n]) {
        continue;
      }
      const double ng = g[e.index] + kMoveCost[m];
      if (ng < g[n]) {
        g[n] = ng;
        parent[n] = e.index;
        heap_.push_back({ng + h(x + kMoveDx[m], y + kMoveDy[m]), n});
        std::push_heap(heap_.begin(), heap_.end(), cmp);
      }
    }
  }
  if (toAll) {
    result.status = SearchStatus::Solved;
    return result;
  }
  if (!reached) {
    result.status = SearchStatus::NoPath;
    return result;
  }
  result.status = SearchStatus::Solved;
  result.length = g[t];
  for (int i = t; i != -1; i = parent[i]) result.path.push_back({i % pw - 1, i / pw - 1});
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
  std::vector<double> d;
  costToGo(grid, source, d);
  return d;
}

void GridSearch::costToGo(const OccupancyGrid& grid, Cell goal, std::vector<double>& out) {
  out.assign(grid.size(), kInf);
  if (!grid.isFree(goal)) return;
  run(grid, goal, goal, true, 0.0, {});
  const int pw = grid.width() + 2;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      const int p = (x + 1) + (y + 1) * pw;
      if (stamp_[p] == current_ && closed_[p]) out[grid.index(x, y)] = g_[p];
    }
}

SearchResult dijkstra(const OccupancyGrid& grid, Cell start, Cell goal) {
  return GridSearch().dijkstra(grid, start, goal);
}

SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal) {
  return GridSearch().astar(grid, start, goal);
}

}  // namespace ompl_dqn::maps
