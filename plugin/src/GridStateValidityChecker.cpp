#include "ompl_dqn/plugin/GridStateValidityChecker.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

namespace ompl_dqn::plugin {

GridStateValidityChecker::GridStateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                   std::shared_ptr<const maps::OccupancyGrid> grid)
    : ompl::base::StateValidityChecker(si) {
  setGrid(std::move(grid));
}

void GridStateValidityChecker::setGrid(std::shared_ptr<const maps::OccupancyGrid> grid) {
  if (!grid || grid->size() == 0) throw ompl::Exception("GridStateValidityChecker", "needs a non-empty grid");
  grid_ = std::move(grid);
}

bool GridStateValidityChecker::isValid(const ompl::base::State* state) const {
  const auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  return grid_->isFree(grid_->worldToCell({s->values[0], s->values[1]}));
}

const GridStateValidityChecker* gridChecker(const ompl::base::SpaceInformation& si) {
  return dynamic_cast<const GridStateValidityChecker*>(si.getStateValidityChecker().get());
}

}  // namespace ompl_dqn::plugin
