#pragma once
// The start and goal of a planner's problem definition, as the grid planners read them (not installed).

#include <ompl/base/Planner.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>

#include <optional>

namespace ompl_dqn::plugin::detail {

// The first start state and one sample of the goal. Returns INVALID_START when there is no start and
// UNRECOGNIZED_GOAL_TYPE when the goal cannot be sampled (after logging why), nothing on success.
inline std::optional<ompl::base::PlannerStatus> readEndpoints(const ompl::base::Planner& planner,
                                                              const ompl::base::State*& start,
                                                              ompl::base::ScopedState<>& goal) {
  const ompl::base::ProblemDefinitionPtr& pdef = planner.getProblemDefinition();
  if (pdef->getStartStateCount() == 0) {
    OMPL_ERROR("%s: no start state", planner.getName().c_str());
    return ompl::base::PlannerStatus::INVALID_START;
  }
  auto* region = dynamic_cast<ompl::base::GoalSampleableRegion*>(pdef->getGoal().get());
  if (region == nullptr || !region->canSample()) {
    OMPL_ERROR("%s: the goal cannot be sampled", planner.getName().c_str());
    return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  start = pdef->getStartState(0);
  region->sampleGoal(goal.get());
  return std::nullopt;
}

}  // namespace ompl_dqn::plugin::detail
