#include "ompl_dqn/plugin/PlannerFactory.h"

#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Exception.h>

#include "ompl_dqn/plugin/DQNPlanner.h"
#include "ompl_dqn/plugin/GridAStar.h"
#include "ompl_dqn/plugin/GridDijkstra.h"
#include "ompl_dqn/plugin/GridGreedy.h"
#include "ompl_dqn/plugin/GridWindow.h"

namespace ompl_dqn::plugin {

std::vector<std::string> plannerNames() {
  return {"RRT", "RRTConnect", "PRM", "RRTstar", "GridDijkstra", "GridAStar", "GridGreedy", "GridWindow"};
}

ompl::base::PlannerPtr makePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si) {
  namespace og = ompl::geometric;
  if (name == "RRT") return std::make_shared<og::RRT>(si);
  if (name == "RRTConnect") return std::make_shared<og::RRTConnect>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "GridDijkstra") return std::make_shared<GridDijkstra>(si);
  if (name == "GridAStar") return std::make_shared<GridAStar>(si);
  if (name == "GridGreedy") return std::make_shared<GridGreedy>(si);
  if (name == "GridWindow") return std::make_shared<GridWindow>(si);
  std::string known;
  for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw ompl::Exception("makePlanner", "unknown planner '" + name + "' (known: " + known + ")");
}

}  // namespace ompl_dqn::plugin

namespace ompl_dqn::plugin {

ompl::base::PlannerPtr makeDqnPlanner(const std::string& name, const std::string& file, bool plain,
                                      const ompl::base::SpaceInformationPtr& si) {
  auto p = std::make_shared<DQNPlanner>(si, name);
  p->setModel(file);
  if (plain) {
    p->setMaskInvalid(false);
    p->setAvoidRevisits(false);
  }
  return p;
}

}  // namespace ompl_dqn::plugin
