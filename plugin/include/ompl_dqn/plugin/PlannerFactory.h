#pragma once
/// \file PlannerFactory.h
/// \brief Planners by name, for command lines and experiment files.

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ompl_dqn::plugin {

/// \brief The names makePlanner() accepts: RRT, RRTConnect, PRM, RRTstar, GridDijkstra, GridAStar,
/// GridGreedy (default safeguards).
std::vector<std::string> plannerNames();

/// \brief A planner for \p si by name (case-sensitive, as in plannerNames()); throws ompl::Exception naming
/// the known planners when \p name is unknown. RRTstar needs a path-length objective on the problem.
ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si);

}  // namespace ompl_dqn::plugin
