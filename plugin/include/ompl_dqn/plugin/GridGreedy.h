#pragma once
/// \file GridGreedy.h
/// \brief The non-learned control for DQNPlanner: the move that brings the agent closest to the goal.

#include "ompl_dqn/plugin/RolloutPlanner.h"

namespace ompl_dqn::plugin {

/// \brief Each step takes the move whose cell is nearest the goal (Euclidean), under the same safeguards as
/// DQNPlanner (RolloutPlanner). What the learned planner adds is measured against it.
class GridGreedy : public RolloutPlanner {
 public:
  /// \brief Planner named "GridGreedy".
  explicit GridGreedy(const ompl::base::SpaceInformationPtr& si);

 protected:
  learning::ActionScorer scorer() override;
};

}  // namespace ompl_dqn::plugin
