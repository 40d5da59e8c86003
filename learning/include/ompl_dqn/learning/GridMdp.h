#pragma once
/// \file GridMdp.h
/// \brief The paper's MDP on an occupancy grid: 8 moves, reward equation (1), a step limit that truncates.

#include <cstdint>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::learning {

/// \brief Number of actions: the moves N, NE, E, SE, S, SW, W, NW (maps::kMoveDx / kMoveDy; N is +y).
inline constexpr int kActions = 8;

/// \brief Options of the MDP.
struct MdpConfig {
  /// \brief Steps after which an episode is truncated (it still bootstraps). 0: 4 * (width + height).
  int maxSteps{0};
  /// \brief Add the potential-based progress term gamma * Phi(s') - Phi(s), Phi = -k b / c, to reward (1);
  /// Phi(s') is taken at the agent's cell after the move (0 at the goal; the unchanged cell after a
  /// collision).
  bool progressTerm{true};
  /// \brief Scale k of the potential Phi = -k b / c (any k keeps the term potential-based).
  double progressScale{1.0};
  /// \brief Measure b of the potential along the grid (the optimal path length to the goal) instead of as the
  /// crow flies. Still potential-based; it only needs the map at training time, never at test time.
  bool geodesicPotential{false};
  /// \brief A cost per unit of path length: every move that does not collide pays stepCost times its length
  /// (1 for a straight move, sqrt 2 for a diagonal) on top of reward (1), so that shorter paths earn more.
  /// 0 (the paper's): none.
  double stepCost{0.0};
  /// \brief Discount used by the progress term (the learner's gamma).
  double gamma{0.97};
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
};

/// \brief What one step did.
struct StepResult {
  double reward{0.0};       ///< Reward (1), plus the progress term when enabled.
  double progress{0.0};     ///< The progress term alone (0 when disabled).
  double stepCost{0.0};     ///< The step cost paid (already in reward; 0 when disabled or on a collision).
  bool terminal{false};     ///< Goal reached or collision: the target does not bootstrap.
  bool truncated{false};    ///< Step limit reached: the episode ends, the target bootstraps.
  bool reachedGoal{false};  ///< The move entered the goal cell.
  bool collided{false};     ///< The move entered an obstacle, left the map or cut a corner.
};

/// \brief One episode on one grid from a start to a goal cell. The grid must outlive the MDP.
class GridMdp {
 public:
  /// \brief A new episode; throws std::invalid_argument when start or goal is not free or they coincide.
  GridMdp(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal, const MdpConfig& config = {});

  /// \brief Applies action \p a (0..7). On a collision the agent stays where it was.
  StepResult step(int a);

  /// \brief The paper's reward (1) for being at \p cell: max(-1, 1 - (a + b) / c), without the terminal
  /// cases.
  double shapedDistanceReward(maps::Cell cell) const;
  /// \brief Phi = -k b / c at \p cell (b geodesic when configured; Euclidean where the goal is unreachable).
  double potential(maps::Cell cell) const;

  /// \brief The grid.
  const maps::OccupancyGrid& grid() const { return *grid_; }
  /// \brief Current cell of the agent.
  maps::Cell agent() const { return agent_; }
  /// \brief Start cell.
  maps::Cell start() const { return start_; }
  /// \brief Goal cell.
  maps::Cell goal() const { return goal_; }
  /// \brief Steps taken.
  int steps() const { return steps_; }
  /// \brief The step limit in force.
  int maxSteps() const { return maxSteps_; }
  /// \brief True once a step was terminal or truncated.
  bool done() const { return done_; }
  /// \brief Visits of each cell in this episode (row-major; the start counts once).
  const std::vector<std::uint16_t>& visits() const { return visits_; }
  /// \brief True when \p a from the current cell would collide.
  bool collides(int a) const;

 private:
  const maps::OccupancyGrid* grid_;
  maps::Cell start_, goal_, agent_;
  MdpConfig config_;
  double c_;
  int maxSteps_;
  int steps_{0};
  bool done_{false};
  std::vector<std::uint16_t> visits_;
  std::vector<double> goalDistance_;  // geodesic distances to the goal (geodesicPotential only)
};

}  // namespace ompl_dqn::learning
