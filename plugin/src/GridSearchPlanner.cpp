#include "ompl_dqn/plugin/GridSearchPlanner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "QueryEndpoints.h"
#include "ompl_dqn/plugin/GridSetup.h"

namespace ompl_dqn::plugin {

namespace ob = ompl::base;

GridSearchPlanner::GridSearchPlanner(const ob::SpaceInformationPtr& si, const std::string& name,
                                     double weight)
    : ob::Planner(si, name), weight_(weight) {
  specs_.approximateSolutions = false;
  specs_.optimizingPaths = true;  // optimal on the grid
  specs_.directed = false;
  specs_.multithreaded = false;
}

void GridSearchPlanner::setup() {
  ob::Planner::setup();
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si_->getStateSpace().get());
  if (space == nullptr || space->getDimension() != 2)
    throw ompl::Exception(getName(), "needs a 2D RealVectorStateSpace");
  if (gridChecker(*si_) == nullptr)
    throw ompl::Exception(getName(),
                          "needs the grid validity checker (use ompl_dqn::plugin::makeGridSetup or "
                          "GridStateValidityChecker)");
  search_.reserve(gridChecker(*si_)->grid());  // the search allocates nothing inside the time limit
}

ob::PlannerStatus GridSearchPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  lastPath_.reset();
  const GridStateValidityChecker* checker = gridChecker(*si_);
  if (checker == nullptr) {
    OMPL_ERROR("%s: the validity checker is not a grid checker", getName().c_str());
    return ob::PlannerStatus::ABORT;
  }
  const maps::OccupancyGrid& grid = checker->grid();
  const ob::State* start = nullptr;
  ob::ScopedState<> goalState(si_);
  if (const auto fault = detail::readEndpoints(*this, start, goalState)) return *fault;
  const maps::WorldPoint ws = toWorld(start), wg = toWorld(goalState.get());
  const maps::Cell sc = grid.worldToCell(ws), gc = grid.worldToCell(wg);

  const maps::SearchResult r = weight_ > 0.0 ? search_.astar(grid, sc, gc, weight_, [&] { return ptc(); })
                                             : search_.dijkstra(grid, sc, gc, [&] { return ptc(); });
  lastExpansions_ = r.expansions;
  switch (r.status) {
    case maps::SearchStatus::InvalidStart:
      OMPL_ERROR("%s: the start state is outside the grid or on a blocked cell", getName().c_str());
      return ob::PlannerStatus::INVALID_START;
    case maps::SearchStatus::InvalidGoal:
      OMPL_ERROR("%s: the goal state is outside the grid or on a blocked cell", getName().c_str());
      return ob::PlannerStatus::INVALID_GOAL;
    case maps::SearchStatus::Stopped:
      return ob::PlannerStatus::TIMEOUT;
    case maps::SearchStatus::NoPath:
      OMPL_INFORM("%s: start and goal are not connected on the grid: no path exists", getName().c_str());
      return ob::PlannerStatus::ABORT;
    case maps::SearchStatus::Solved:
      break;
  }
  // Exact start, the centres of the cells in between, exact goal. Every segment stays inside the
  // 1 x 2 or 2 x 2 block of the two cells it joins, which the no-corner-cutting rule keeps free.
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  ob::ScopedState<> s(si_);
  const auto append = [&](maps::WorldPoint p) {
    s[0] = p.x;
    s[1] = p.y;
    path->append(s.get());
  };
  append(ws);
  for (std::size_t i = 1; i + 1 < r.path.size(); ++i) append(grid.cellCenter(r.path[i]));
  append(wg);
  lastLength_ = r.length;
  lastPath_ = path;
  pdef_->addSolutionPath(path, false, 0.0, getName());
  return ob::PlannerStatus::EXACT_SOLUTION;
}

void GridSearchPlanner::clear() {
  ob::Planner::clear();
  lastPath_.reset();
  lastExpansions_ = 0;
  lastLength_ = 0.0;
}

void GridSearchPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["expansions INTEGER"] = std::to_string(lastExpansions_);
  data.properties["path cells INTEGER"] = std::to_string(lastPath_ ? lastPath_->getStateCount() : 0);
  if (!lastPath_) return;
  data.properties["optimal length REAL"] = std::to_string(lastLength_);
  const std::vector<ob::State*>& states = lastPath_->getStates();
  std::vector<unsigned int> ids;
  for (const ob::State* st : states) ids.push_back(data.addVertex(ob::PlannerDataVertex(st)));
  data.markStartState(states.front());
  data.markGoalState(states.back());
  for (std::size_t i = 1; i < ids.size(); ++i) data.addEdge(ids[i - 1], ids[i]);
}

}  // namespace ompl_dqn::plugin
