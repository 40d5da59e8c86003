#include <ompl/util/Exception.h>

#include "ompl_dqn/plugin/GridAStar.h"
#include "ompl_dqn/plugin/GridDijkstra.h"
#include "CheckedParam.h"

namespace ompl_dqn::plugin {

GridDijkstra::GridDijkstra(const ompl::base::SpaceInformationPtr& si)
    : GridSearchPlanner(si, "GridDijkstra", 0.0) {}

GridAStar::GridAStar(const ompl::base::SpaceInformationPtr& si) : GridSearchPlanner(si, "GridAStar", 1.0) {
  declareCheckedParam<double>(params_, "weight", this, &GridAStar::setWeight, &GridAStar::getWeight,
                              "1.:0.1:10.");
}

void GridAStar::setWeight(double weight) {
  if (!(weight >= 1.0)) throw ompl::Exception(getName(), "weight must be >= 1");
  weight_ = weight;
}

}  // namespace ompl_dqn::plugin
