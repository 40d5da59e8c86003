#pragma once
/// \file RolloutPlanner.h
/// \brief The shared machinery of DQNPlanner and GridGreedy: a policy rolled out cell by cell with
/// safeguards.

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <memory>
#include <string>

#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::plugin {

/// \brief An ompl::base::Planner that rolls a scoring policy out on the problem's grid and returns the path
/// exact start -> cell centres -> exact goal.
///
/// The grid is the GridStateValidityChecker's when the problem has one; otherwise cells of side `cell_size`
/// over the state space bounds are asked of the validity checker at their centres, lazily, as the rollout
/// needs them, and each move of the path is checked with the motion validator (a move that fails blocks its
/// cell and the rollout is repeated).
/// Parameters: `max_steps` (0: 4 (W + H)), `mask_invalid`, `avoid_revisits`, `fallback` ("none" or "search":
/// when the rollout fails, weighted A* from the start with equal f ordered by the policy's scores, complete
/// on the grid, at most `fallback_weight` (default 1.5, >= 1) times optimal), `detour_limit` (with the
/// fallback, the rollout hands over to it once its length plus the octile distance left exceeds this times
/// the start-goal octile distance, so every path is at most max(detour_limit, fallback_weight) times
/// optimal; default 1.5, 0: none), `shorten_band` (cells, default 0: off; above 0 a path that reaches the
/// goal is replaced by the optimal path among the cells within that Chebyshev distance of it, never longer:
/// a post-processing step like OMPL's path simplification, the rollout's own length kept in the run
/// property "rollout length REAL"), `cell_size` (metres, for
/// problems without a grid checker; the bounds may span at most kMaxLazyCells of them, else solve() returns
/// ABORT with an error naming cell_size). With every safeguard off it is the plain greedy policy. Statuses:
/// INVALID_START / INVALID_GOAL for blocked or outside endpoints, UNRECOGNIZED_GOAL_TYPE for goals that
/// cannot be sampled, TIMEOUT when the termination condition stops it before it reaches anything,
/// APPROXIMATE_SOLUTION (the path to the visited cell nearest the goal) when it falls short, EXACT_SOLUTION.
/// PlannerData holds the last path; its properties "steps INTEGER", "masked moves INTEGER", "revisits
/// INTEGER", "fallback used BOOLEAN", "stopped BOOLEAN" (the termination condition ended the rollout or its
/// fallback before either finished: a time limit, not the method, decided the result), "expansions INTEGER",
/// "scored expansions INTEGER" (the fallback's expansions whose scores it asked for, to order equal f) and
/// "rollout length REAL" (metres, before shorten_band) go into OMPL benchmark logs.
class RolloutPlanner : public ompl::base::Planner {
 public:
  /// \brief The most cells of side `cell_size` a problem without a grid checker may span (256 MB of cells).
  static constexpr long long kMaxLazyCells = 1LL << 28;
  /// \brief A planner named \p name.
  RolloutPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name);

  /// \brief Checks the state space (a 2D RealVectorStateSpace); throws ompl::Exception otherwise.
  void setup() override;
  /// \brief Rolls the policy out.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// \brief Forgets the last path and the cells learned from a foreign validity checker (keeps the policy).
  void clear() override;
  /// \brief The last path as a chain, start and goal marked, and the run properties.
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// \brief Step limit (0: automatic).
  void setMaxSteps(int steps);
  /// \brief Step limit.
  int getMaxSteps() const { return options_.maxSteps; }
  /// \brief Mask moves that collide.
  void setMaskInvalid(bool on) { options_.maskInvalid = on; }
  /// \brief Whether moves that collide are masked.
  bool getMaskInvalid() const { return options_.maskInvalid; }
  /// \brief Prefer moves to unvisited cells.
  void setAvoidRevisits(bool on) { options_.avoidRevisits = on; }
  /// \brief Whether unvisited cells are preferred.
  bool getAvoidRevisits() const { return options_.avoidRevisits; }
  /// \brief "none" or "search"; throws ompl::Exception otherwise.
  void setFallback(const std::string& fallback);
  /// \brief "none" or "search".
  std::string getFallback() const { return options_.fallback ? "search" : "none"; }
  /// \brief The fallback's length bound w (>= 1; 1: optimal); throws ompl::Exception otherwise.
  void setFallbackWeight(double weight);
  /// \brief The fallback's length bound.
  double getFallbackWeight() const { return options_.fallbackWeight; }
  /// \brief The rollout's length limit in the complete mode (0: none, else >= 1); throws ompl::Exception
  /// otherwise.
  void setDetourLimit(double limit);
  /// \brief The rollout's length limit in the complete mode.
  double getDetourLimit() const { return options_.detourLimit; }
  /// \brief Band (cells) of the path shortening, 0: off; throws ompl::Exception unless in [0, 64].
  void setShortenBand(int band);
  /// \brief Band of the path shortening.
  int getShortenBand() const { return shortenBand_; }
  /// \brief Cell side in metres for problems without a grid checker; throws ompl::Exception unless > 0.
  void setCellSize(double size);
  /// \brief Cell side for problems without a grid checker.
  double getCellSize() const { return cellSize_; }

 protected:
  /// \brief The policy's scores.
  virtual learning::ActionScorer scorer() = 0;
  /// \brief Cells around the agent that the scores read (for problems without a grid checker).
  virtual int revealRadius() const { return 1; }
  /// \brief The frame the scores are chosen in, for breaking ties (RolloutOptions::tieFrame); none: world.
  virtual learning::FrameFn tieFrame() const { return {}; }

 private:
  const maps::OccupancyGrid* cells();
  learning::RolloutOptions options_;
  double cellSize_{0.1};
  int shortenBand_{0};
  double rolloutLength_{0.0};  // metres, the rollout's path before shortening (0 without a path to the goal)
  maps::GridSearch search_;    // the shortening's buffers, reused from solve to solve
  learning::RolloutWorkspace workspace_;       // the rollout's and its fallback's, the same
  std::shared_ptr<maps::OccupancyGrid> lazy_;  // cells asked of a foreign validity checker (Unknown: not yet)
  std::weak_ptr<const ompl::base::StateValidityChecker>
      lazyChecker_;  // the checker lazy_'s cells were asked of
  std::shared_ptr<ompl::geometric::PathGeometric> lastPath_;
  learning::RolloutResult last_;
};

}  // namespace ompl_dqn::plugin
