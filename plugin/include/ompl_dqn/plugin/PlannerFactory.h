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

/// \brief A DQNPlanner named \p name with the model \p file: the default safeguards, or none when \p plain
/// (the paper's greedy policy). Throws ompl::Exception when the model cannot be loaded.
ompl::base::PlannerPtr makeDqnPlanner(const std::string& name, const std::string& file, bool plain,
                                      const ompl::base::SpaceInformationPtr& si);

}  // namespace ompl_dqn::plugin
