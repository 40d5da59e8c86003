#pragma once
/// \file Rollout.h
/// \brief A policy rolled out cell by cell on a grid, with the safeguards of DQNPlanner and GridGreedy.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::learning {

/// \brief Scores of the 8 actions (higher is better) for the agent at \p agent with goal \p goal, given the
/// visit counts of the rollout so far.
using ActionScorer = std::function<void(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                        const std::vector<std::uint16_t>& visits, float scores[kActions])>;

/// \brief The symmetry (GridSymmetry.h) of the frame a scorer chose its scores in, for the state (agent,
/// goal, visits); ObservationEncoder::frame is one.
using FrameFn = std::function<int(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                  const std::vector<std::uint16_t>& visits)>;

/// \brief Safeguards. With all of them off the rollout is the plain greedy policy.
struct RolloutOptions {
  int maxSteps{0};           ///< Step limit (0: 4 * (width + height)).
  bool maskInvalid{true};    ///< Never take a move that collides: take the best one that does not.
  bool avoidRevisits{true};  ///< Prefer the best move to a cell not yet visited.
  /// \brief When the rollout fails, search from the start: weighted A* (f = g + w h, octile h) with equal f
  /// ordered by the scorer's preference for the move that reached a cell (the scorer is asked for a cell's
  /// scores only when that order is needed, at some later point of the search: the order is that of scoring
  /// every expansion as long as the scorer and tieFrame are functions of their arguments, as this project's
  /// are). Complete on the grid; the path is
  /// at most fallbackWeight times optimal (weighted A* with a consistent heuristic, no reopening).
  bool fallback{false};
  /// \brief The fallback's weight w >= 1 (1: an optimal path).
  double fallbackWeight{1.5};
  /// \brief With the fallback: the rollout gives up, and the fallback searches, as soon as its length so
  /// far plus the octile distance left exceeds detourLimit times the octile distance from start to goal (a
  /// lower bound of the optimum), so that any path the complete mode returns is at most max(detourLimit,
  /// fallbackWeight) times optimal (0: no limit, the rollout runs to maxSteps; else >= 1).
  double detourLimit{1.5};
  /// \brief Where scores tie, the order of the moves: without a frame, lower world action first; with one,
  /// lower action of the scorer's frame first (asked only when a tie occurs), so that the safeguards' choices
  /// are as equivariant as the scores.
  FrameFn tieFrame;
  /// \brief Called with each cell the fallback expands, before its moves are tried, for a grid whose cells
  /// are found out as they are needed (RolloutPlanner's cells asked of a foreign validity checker): the
  /// cell's 8 neighbours must be known when it returns. Empty: the grid is known.
  std::function<void(maps::Cell)> beforeExpanding;
};

/// \brief What a rollout did.
struct RolloutResult {
  std::vector<maps::Cell>
      path;                   ///< Cells from the start; ends at the goal when reached, else where it stopped.
  bool reached{false};        ///< The path ends at the goal.
  bool collided{false};       ///< The greedy move collided (only without maskInvalid).
  bool stopped{false};        ///< The stop callback fired.
  int steps{0};               ///< Greedy steps taken.
  int maskedMoves{0};         ///< Steps where the best-scoring move was masked because it collides.
  int revisits{0};            ///< Steps into an already visited cell.
  bool fallbackUsed{false};   ///< The fallback search ran.
  bool detourStopped{false};  ///< The rollout stopped at the detour limit (then the fallback ran).
  std::size_t expansions{0};  ///< Cells the fallback expanded.
  /// \brief Expanded cells whose scores the fallback asked for: those whose children met an entry of equal
  /// f in its queue, where the scores decide the order.
  std::size_t scoredExpansions{0};
  maps::Cell closest;  ///< The visited cell nearest the goal (Euclidean).
};

/// \brief The buffers of a rollout, the size of the grid, kept from one rollout to the next so that a rollout
/// costs what its path and its fallback's expansions cost, not what the map's size does: the visit counts
/// (all zero between rollouts: a rollout resets the cells it visited) and the fallback search's per-cell
/// state (reset through the list of the cells it touched).
class RolloutWorkspace {
 public:
  /// \brief Sizes the buffers for grids of \p cells cells, the fallback's too when \p fallback (a rollout on
  /// a larger grid grows them, the fallback's when it runs).
  void reserve(std::size_t cells, bool fallback);

 private:
  void reserveSearch(std::size_t cells);
  void clearVisits();  // the visited cells' counts back to 0
  void clearSearch();  // the fallback's touched cells back to unset
  friend RolloutResult rollout(const maps::OccupancyGrid&, maps::Cell, maps::Cell, const ActionScorer&,
                               const RolloutOptions&, const std::function<bool()>&, RolloutWorkspace&);
  std::vector<std::uint16_t> visits_;  // all zero outside a rollout
  std::vector<std::size_t> visited_;   // the cells whose visits_ the rollout set
  std::vector<double> g_;              // the fallback's path costs, +infinity outside its search
  std::vector<std::int64_t> parent_;   // and parents
  std::vector<std::uint8_t> closed_;   // and closed flags, 0 outside its search
  std::vector<std::size_t> touched_;   // the cells whose g_ the search set
};

/// \brief Rolls \p score out from \p start towards \p goal on \p grid (start and goal must be free).
/// \p stop is polled every step and every fallback expansion. The buffers are \p workspace's.
RolloutResult rollout(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                      const ActionScorer& score, const RolloutOptions& options,
                      const std::function<bool()>& stop, RolloutWorkspace& workspace);

/// \brief The same with buffers of its own (allocated for this rollout: O(map) work).
RolloutResult rollout(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                      const ActionScorer& score, const RolloutOptions& options,
                      const std::function<bool()>& stop = {});

/// \brief The non-learned control: the score of a move is minus the Euclidean distance from its cell to the
/// goal.
void greedyDistanceScores(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                          const std::vector<std::uint16_t>& visits, float scores[kActions]);

}  // namespace ompl_dqn::learning
