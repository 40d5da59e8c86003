#include "ompl_dqn/plugin/GridSetup.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include "ompl_dqn/plugin/GridMotionValidator.h"

namespace ompl_dqn::plugin {

namespace ob = ompl::base;

maps::WorldPoint toWorld(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

ompl::geometric::SimpleSetupPtr makeGridSetup(std::shared_ptr<const maps::OccupancyGrid> grid,
                                              std::optional<maps::Cell> start,
                                              std::optional<maps::Cell> goal) {
  if (!grid || grid->size() == 0) throw ompl::Exception("makeGridSetup", "needs a non-empty grid");
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  const maps::WorldPoint lo = grid->origin(), hi = grid->upperCorner();
  bounds.setLow(0, lo.x);
  bounds.setLow(1, lo.y);
  bounds.setHigh(0, hi.x);
  bounds.setHigh(1, hi.y);
  space->setBounds(bounds);
  auto ss = std::make_shared<ompl::geometric::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
  auto checker = std::make_shared<GridStateValidityChecker>(si, std::move(grid));
  si->setStateValidityChecker(checker);
  si->setMotionValidator(std::make_shared<GridMotionValidator>(si, checker));
  if (start && goal) setGridStartAndGoal(*ss, *start, *goal);
  return ss;
}

void setGridStartAndGoal(ompl::geometric::SimpleSetup& ss, maps::Cell start, maps::Cell goal) {
  const maps::OccupancyGrid& grid = gridCheckerOf(ss).grid();
  ob::ScopedState<> s(ss.getStateSpace()), g(ss.getStateSpace());
  const maps::WorldPoint ws = grid.cellCenter(start), wg = grid.cellCenter(goal);
  s[0] = ws.x;
  s[1] = ws.y;
  g[0] = wg.x;
  g[1] = wg.y;
  ss.setStartAndGoalStates(s, g, 1e-9);
}

const GridStateValidityChecker& gridCheckerOf(const ompl::geometric::SimpleSetup& ss) {
  const GridStateValidityChecker* c = gridChecker(*ss.getSpaceInformation());
  if (c == nullptr)
    throw ompl::Exception("gridCheckerOf", "the setup's validity checker is not a grid checker");
  return *c;
}

}  // namespace ompl_dqn::plugin
