#include "ompl_dqn/plugin/GridWindow.h"

#include <ompl/util/Exception.h>

#include <stdexcept>
#include "CheckedParam.h"

namespace ompl_dqn::plugin {

GridWindow::GridWindow(const ompl::base::SpaceInformationPtr& si)
    : RolloutPlanner(si, "GridWindow"), window_(radius_, penalty_) {
  declareCheckedParam<int>(params_, "radius", this, &GridWindow::setRadius, &GridWindow::getRadius, "1:1:32");
  declareCheckedParam<double>(params_, "visited_penalty", this, &GridWindow::setVisitedPenalty,
                              &GridWindow::getVisitedPenalty, "0.:0.1:100.");
}

void GridWindow::setRadius(int radius) { rebuild(radius, penalty_); }

void GridWindow::setVisitedPenalty(double penalty) { rebuild(radius_, penalty); }

void GridWindow::rebuild(int radius, double penalty) {
  try {
    window_ = learning::WindowSearchScorer(radius, penalty);
  } catch (const std::invalid_argument& e) {
    throw ompl::Exception(getName(), e.what());
  }
  radius_ = radius;
  penalty_ = penalty;
}

learning::ActionScorer GridWindow::scorer() {
  return [this](const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                const std::vector<std::uint16_t>& visits,
                float scores[learning::kActions]) { window_(grid, agent, goal, visits, scores); };
}

}  // namespace ompl_dqn::plugin
