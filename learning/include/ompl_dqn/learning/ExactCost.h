#pragma once
/// \file ExactCost.h
/// \brief Exact-cost labels: the optimal cost of each of the 8 moves from a cell, read off one reverse
/// Dijkstra from the goal (maps::GridSearch::costToGo). For training only: planning never sees them.

#include <cstdint>
#include <memory>
#include <vector>

#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/Replay.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::learning {

/// \brief Regrets are capped here (cells): a colliding move, one that cannot reach the goal, or a long detour
/// all count this much (the window prior's floor, ObservationEncoder.h).
inline constexpr double kRegretCap = 8.0;

/// \brief The optimal cost to the goal of taking each move at \p cell, then going on optimally: the move's
/// step cost (1 or sqrt 2) plus \p costToGo of the target cell; infinity for a move that collides (blocked or
/// outside target, corner cut) or whose target cannot reach the goal. \p costToGo is row-major over \p grid,
/// as maps::GridSearch::costToGo writes it. The move onto the goal costs its step.
void moveCosts(const maps::OccupancyGrid& grid, const std::vector<double>& costToGo, maps::Cell cell,
               double costs[kActions]);

/// \brief Bit a set for each optimal move at \p cell: the moves whose moveCosts() equal the cell's optimal
/// cost-to-go within \p tolerance (cells). 0 when the cell is the goal, blocked, or cannot reach the goal.
std::uint8_t optimalMoves(const maps::OccupancyGrid& grid, const std::vector<double>& costToGo,
                          maps::Cell cell, double tolerance = 1e-9);

/// \brief The exact-cost labels of one training episode: the optimal moves from every cell towards its
/// goal (one reverse Dijkstra per goal), in the frame each state is encoded in. The labeller keeps its
/// search's storage between goals, so a run allocates once per map size.
class OptimalMoveLabels {
 public:
  /// \brief \p horizon > 0: the labels know the map only within that Chebyshev distance of the labelled cell
  /// and assume free space beyond (a Dijkstra in the (2 horizon + 1)^2 window, then the octile distance to
  /// the goal from its border: the window control's scores, WindowSearch.h, at that radius); 0 (the
  /// default): the whole map. Throws std::invalid_argument outside [0, 32]. Takes effect at the next reset.
  void setHorizon(int horizon);
  /// \brief Labels towards \p goal on \p grid (which must outlive the labels' use).
  void reset(const maps::OccupancyGrid& grid, maps::Cell goal);
  /// \brief The label of a state at \p cell encoded in symmetry \p frame (GridSymmetry.h): optimalMoves()
  /// as the frame makes the set, and each frame action's regret (moveCosts() minus the cell's cost-to-go,
  /// at most kRegretCap; all kRegretCap where the goal cannot be reached, all 0 at the goal).
  MoveLabel at(maps::Cell cell, int frame) const;
  /// \brief As at(), with \p penalty x the visits (\p visits, row-major over the grid) of each move's target
  /// cell added to its regret, then the regrets shifted so that the best move's is 0 again; the optimal moves
  /// are the best ones so penalised. \p penalty 0 gives at(). With a horizon the penalty is charged instead
  /// on every cell the window's paths enter, as the window control charges it.
  MoveLabel at(maps::Cell cell, int frame, const std::vector<std::uint16_t>& visits, double penalty) const;

 private:
  // The cost of each world move at \p cell and the cell's best (infinite where the goal is out of reach; 0
  // at the goal and at a blocked cell, whose labels are all 0); with a horizon, the window's search charges
  // \p penalty x \p visits on every cell its paths enter.
  void costs(maps::Cell cell, const std::vector<std::uint16_t>& visits, double penalty,
             double moveCost[kActions], double& best) const;
  MoveLabel label(maps::Cell cell, int frame, const std::vector<std::uint16_t>& visits, double penalty) const;

  const maps::OccupancyGrid* grid_{nullptr};
  maps::Cell goal_;
  int horizon_{0}, nextHorizon_{0};  // nextHorizon_: setHorizon's, from the next reset on
  maps::GridSearch search_;
  std::vector<double> costToGo_;
  mutable std::unique_ptr<WindowSearchScorer> window_;  // with a horizon, of its radius and windowPenalty_
  mutable double windowPenalty_{0.0};
  std::vector<std::uint16_t> noVisits_;  // the window's visit counts: none
};

}  // namespace ompl_dqn::learning
