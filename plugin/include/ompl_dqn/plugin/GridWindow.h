#pragma once
/// \file GridWindow.h
/// \brief The stronger control for DQNPlanner: Dijkstra inside the network's own window.

#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/plugin/RolloutPlanner.h"

namespace ompl_dqn::plugin {

/// \brief Each step searches the (2 radius + 1)^2 window around the agent (learning::WindowSearchScorer) and
/// takes the first move towards the border cell (or the goal, when inside) of least in-window cost plus
/// octile distance to the goal, under the same safeguards as DQNPlanner (RolloutPlanner). Parameters, beside
/// RolloutPlanner's: `radius` (default 4, the network's 9 x 9 window) and `visited_penalty` (cells of cost
/// added per visit to a visited cell inside the search; default 0). What the window alone allows: the
/// learned planner earns its place by beating it.
class GridWindow : public RolloutPlanner {
 public:
  /// \brief Planner named "GridWindow".
  explicit GridWindow(const ompl::base::SpaceInformationPtr& si);
  /// \brief Window radius in [1, 32]; throws ompl::Exception otherwise.
  void setRadius(int radius);
  /// \brief Window radius.
  int getRadius() const { return radius_; }
  /// \brief Cost per visit of a visited cell, >= 0; throws ompl::Exception otherwise.
  void setVisitedPenalty(double penalty);
  /// \brief Cost per visit of a visited cell.
  double getVisitedPenalty() const { return penalty_; }

 protected:
  learning::ActionScorer scorer() override;
  int revealRadius() const override { return radius_; }

 private:
  void rebuild(int radius, double penalty);  // the scorer for these parameters; throws ompl::Exception
  int radius_{4};
  double penalty_{0.0};
  learning::WindowSearchScorer window_;
};

}  // namespace ompl_dqn::plugin
