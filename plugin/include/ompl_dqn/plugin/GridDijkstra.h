#pragma once
/// \file GridDijkstra.h
/// \brief Dijkstra's algorithm on the planning grid, as an OMPL planner.

#include "ompl_dqn/plugin/GridSearchPlanner.h"

namespace ompl_dqn::plugin {

/// \brief Dijkstra (E. W. Dijkstra, "A note on two problems in connexion with graphs", 1959) on the
/// 8-connected, no-corner-cutting grid: optimal on the grid, the Dijkstra-style baseline. No parameters.
class GridDijkstra : public GridSearchPlanner {
 public:
  /// \brief Planner named "GridDijkstra".
  explicit GridDijkstra(const ompl::base::SpaceInformationPtr& si);
};

}  // namespace ompl_dqn::plugin
