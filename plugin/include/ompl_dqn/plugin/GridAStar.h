#pragma once
/// \file GridAStar.h
/// \brief A* with the octile heuristic on the planning grid, as an OMPL planner.

#include "ompl_dqn/plugin/GridSearchPlanner.h"

namespace ompl_dqn::plugin {

/// \brief A* (Hart, Nilsson and Raphael, 1968) with the octile heuristic on the 8-connected,
/// no-corner-cutting grid. Parameter `weight` (>= 1): 1 is optimal; larger values give weighted A*,
/// whose paths are at most weight x optimal.
class GridAStar : public GridSearchPlanner {
 public:
  /// \brief Planner named "GridAStar", weight 1.
  explicit GridAStar(const ompl::base::SpaceInformationPtr& si);
  /// \brief Sets the heuristic weight; throws ompl::Exception unless weight >= 1.
  void setWeight(double weight);
  /// \brief The heuristic weight.
  double getWeight() const { return weight_; }
};

}  // namespace ompl_dqn::plugin
