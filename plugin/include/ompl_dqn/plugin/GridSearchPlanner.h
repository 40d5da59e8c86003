#pragma once
/// \file GridSearchPlanner.h
/// \brief The shared machinery of GridDijkstra and GridAStar: optimal search on the planning grid.

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::plugin {

/// \brief An ompl::base::Planner that searches the 8-connected, no-corner-cutting grid of the problem's
/// GridStateValidityChecker and returns the path exact start -> cell centres -> exact goal.
///
/// Statuses: INVALID_START / INVALID_GOAL for endpoints outside the grid or on blocked cells,
/// UNRECOGNIZED_GOAL_TYPE for goals that cannot be sampled, TIMEOUT when the termination condition fires,
/// ABORT when start and goal are not connected (the grid proves no path exists), EXACT_SOLUTION otherwise.
/// PlannerData holds the last path; its properties the expansions and path cells.
class GridSearchPlanner : public ompl::base::Planner {
 public:
  /// \brief Searches with A* of heuristic weight \p weight (0: Dijkstra).
  GridSearchPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name, double weight);

  /// \brief Checks that the space is a 2D RealVectorStateSpace and the validity checker a grid checker;
  /// throws ompl::Exception otherwise.
  void setup() override;
  /// \brief Runs the search.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// \brief Forgets the last path.
  void clear() override;
  /// \brief The last path's states as a chain, start and goal marked; properties "expansions INTEGER",
  /// "path cells INTEGER" and "optimal length REAL" (cells).
  void getPlannerData(ompl::base::PlannerData& data) const override;

 protected:
  /// \brief Heuristic weight: 0 Dijkstra, 1 A* (optimal), > 1 weighted A*.
  double weight_;

 private:
  maps::GridSearch search_;
  std::shared_ptr<ompl::geometric::PathGeometric> lastPath_;  // its states back the PlannerData vertices
  std::size_t lastExpansions_{0};
  double lastLength_{0.0};
};

}  // namespace ompl_dqn::plugin
