#include "ompl_dqn/plugin/GridGreedy.h"

namespace ompl_dqn::plugin {

GridGreedy::GridGreedy(const ompl::base::SpaceInformationPtr& si) : RolloutPlanner(si, "GridGreedy") {}

learning::ActionScorer GridGreedy::scorer() { return learning::greedyDistanceScores; }

}  // namespace ompl_dqn::plugin
