#pragma once
/// \file WindowSearch.h
/// \brief The window control (planner GridWindow): Dijkstra inside the network's own window around the agent,
/// the octile distance from each window border cell (and the goal when it is inside) to the goal, the first
/// move of the best. It shows what the window alone allows.

#include <cstdint>
#include <vector>

#include "ompl_dqn/learning/Rollout.h"

namespace ompl_dqn::learning {

/// \brief An ActionScorer: the score of a move is minus the least cost, over the targets, of the in-window
/// path that starts with that move plus the octile distance of the target to the goal (so the best move is
/// the first move of the best path of a Dijkstra inside the window from the agent). Targets: the window's
/// border cells and the goal when it lies inside the window. The path cost of entering a cell is its step (1
/// or sqrt 2) plus visitedPenalty times the cell's visit count. Moves that collide or lead to no target score
/// -infinity. Cells outside the window are not searched; no allocation after the first call (the buffers are
/// the scorer's).
class WindowSearchScorer {
 public:
  /// \brief The largest visited-cell penalty, cells per visit.
  static constexpr double kMaxVisitedPenalty = 1e6;
  /// \brief A (2 radius + 1)^2 window (radius in [1, 32]; throws std::invalid_argument naming the option),
  /// \p visitedPenalty in [0, kMaxVisitedPenalty] cells per visit.
  explicit WindowSearchScorer(int radius = 4, double visitedPenalty = 0.0);
  /// \brief The scores (ActionScorer's signature).
  void operator()(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                  const std::vector<std::uint16_t>& visits, float scores[kActions]);

 private:
  int radius_, side_, stride_, words_;  // words_: 64-bit words of a bit set of the framed window's cells
  double penalty_;
  // Window-local, row-major with a blocked frame: index (u + 1) + (v + 1) stride_, stride_ = side + 2.
  std::vector<double> cost_;          // least cost to a target and on to the goal
  std::vector<double> entering_;      // the visited penalty of moving into the cell
  std::vector<std::uint8_t> free_;    // free cells of the grid inside the window
  std::vector<std::uint8_t> open_;    // free and not closed yet
  std::vector<std::uint8_t> keep_;    // all bits but the move from the centre to the cell, if it is one
  std::vector<std::uint8_t> bucket_;  // the bucket whose bit set holds the cell
  std::vector<std::uint64_t> bits_;   // the buckets' bit sets, words_ words each
  std::vector<int> targets_;          // the free border cells (and the goal) of one search
};

}  // namespace ompl_dqn::learning
