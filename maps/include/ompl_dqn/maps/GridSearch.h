#pragma once
/// \file GridSearch.h
/// \brief Dijkstra and A* on the 8-connected, no-corner-cutting grid: the ground truth for
/// solvability and optimal length.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief sqrt(2), the cost of a diagonal move in cells.
inline constexpr double kSqrt2 = 1.41421356237309504880;

/// \brief The 8 moves in the order N, NE, E, SE, S, SW, W, NW (N is +y, north up).
inline constexpr int kMoveDx[8] = {0, 1, 1, 1, 0, -1, -1, -1};
/// \brief y steps of the 8 moves, same order as kMoveDx.
inline constexpr int kMoveDy[8] = {1, 1, 0, -1, -1, -1, 0, 1};

/// \brief True when the move from free cell \p from by (dx, dy) is allowed: the target is free and, for a
/// diagonal, both orthogonal neighbours are free (no corner cutting).
bool moveAllowed(const OccupancyGrid& grid, Cell from, int dx, int dy);

/// \brief Octile distance between two cells: the optimal length on an empty grid.
inline double octileDistance(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x), dy = std::abs(a.y - b.y);
  const int lo = dx < dy ? dx : dy, hi = dx < dy ? dy : dx;
  return (hi - lo) + kSqrt2 * lo;
}

/// \brief Outcome of a search.
enum class SearchStatus {
  Solved,        ///< A path was found; it is optimal (for A*, with weight 1).
  NoPath,        ///< Start and goal are not connected.
  InvalidStart,  ///< Start out of bounds or not free.
  InvalidGoal,   ///< Goal out of bounds or not free.
  Stopped,       ///< The stop callback asked to stop.
};

/// \brief Result of a search.
struct SearchResult {
  SearchStatus status{SearchStatus::NoPath};  ///< What happened.
  double length{0.0};                         ///< Path length in cells (Solved only).
  std::vector<Cell> path;                     ///< Start to goal inclusive (Solved only).
  std::size_t expansions{0};                  ///< Cells taken from the open list.
  /// \brief status == Solved.
  bool solved() const { return status == SearchStatus::Solved; }
};

/// \brief Dijkstra and A* with reusable buffers, so repeated queries allocate nothing.
///
/// Not thread-safe; use one instance per thread. The grid must outlive the calls that use it.
class GridSearch {
 public:
  /// \brief Polled every 1024 expansions; returning true stops the search with Stopped.
  using StopFn = std::function<bool()>;

  /// \brief Sizes the search's arrays for grids of \p grid's extent, so that the searches that follow
  /// allocate nothing (a planner does it in setup(), outside its time limit).
  void reserve(const OccupancyGrid& grid);
  /// \brief Dijkstra from \p start to \p goal.
  SearchResult dijkstra(const OccupancyGrid& grid, Cell start, Cell goal, const StopFn& stop = {});
  /// \brief A* with the octile heuristic multiplied by \p weight (1: optimal; > 1: weighted A*,
  /// at most weight x optimal).
  SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal, double weight = 1.0,
                     const StopFn& stop = {});
  /// \brief A* restricted to a band around a path: the optimal path from \p corridor's first cell to its
  /// last over the free cells within Chebyshev distance \p band of some corridor cell and the cells beside
  /// its diagonal moves (band >= 0; a diagonal move needs both cells beside it free and in the band). When
  /// the corridor is itself a path of allowed moves, the result is solved and no longer than it. Cost
  /// O(corridor (2 band + 1)^2) to mark the band (and to unmark the previous call's), plus the search of the
  /// band's cells: nothing of the grid's size, unless another search filled the passability array since.
  SearchResult astarWithin(const OccupancyGrid& grid, const std::vector<Cell>& corridor, int band,
                           const StopFn& stop = {});
  /// \brief Optimal distance in cells from \p source to every cell (infinity where unreachable or blocked),
  /// row-major. Empty when \p source is not free.
  std::vector<double> distancesFrom(const OccupancyGrid& grid, Cell source);
  /// \brief The optimal cost-to-go of every cell: one reverse Dijkstra from \p goal (moves are symmetric on
  /// this grid, corner rule included), written row-major into \p out (resized to the grid; infinity where
  /// the goal is unreachable or the cell blocked; all infinity when \p goal is not free). Reuses \p out's
  /// storage, so repeated calls on one grid size allocate nothing.
  void costToGo(const OccupancyGrid& grid, Cell goal, std::vector<double>& out);

 private:
  // toAll: ignore goal and settle every reachable cell (distancesFrom).
  SearchResult run(const OccupancyGrid& grid, Cell start, Cell goal, bool toAll, double weight,
                   const StopFn& stop);
  // The search itself, on the passability array free_ as it stands.
  SearchResult search(const OccupancyGrid& grid, Cell start, Cell goal, bool toAll, double weight,
                      const StopFn& stop);
  // Copies the grid into free_, then begins a search.
  void reset(const OccupancyGrid& grid);
  // A new stamp and an empty heap.
  void begin();

  std::vector<double> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t>
      stamp_;  // g_/parent_/closed_ are valid where stamp_ == current_ (padded indices)
  std::vector<std::uint8_t> closed_;
  std::vector<std::uint8_t> free_;  // passability with a blocked border
  // With bandOnly_, free_ is 0 but at the padded indices banded_ lists (astarWithin's band, to be unmarked);
  // without, it may hold the whole grid (reset()).
  std::vector<std::int32_t> banded_;
  bool bandOnly_{true};
  int width_{-1}, height_{-1};  // the shape the buffers (and free_'s border) were laid out for
  std::uint32_t current_{0};
  struct Entry {
    double f;            // g + heuristic
    std::int32_t index;  // padded cell index
  };
  std::vector<Entry> heap_;
};

/// \brief One-shot Dijkstra (allocates its buffers).
SearchResult dijkstra(const OccupancyGrid& grid, Cell start, Cell goal);
/// \brief One-shot A* with the octile heuristic.
SearchResult astar(const OccupancyGrid& grid, Cell start, Cell goal);

}  // namespace ompl_dqn::maps
