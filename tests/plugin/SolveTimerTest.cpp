#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/plugin/GridAStar.h"
#include "ompl_dqn/plugin/GridSetup.h"
#include "ompl_dqn/plugin/SolveTimer.h"

using namespace ompl_dqn;
namespace ob = ompl::base;

TEST(SolveTimer, ForwardsNameParametersSolveAndPlannerDataAndTimesTheSolve) {
  auto grid = std::make_shared<maps::OccupancyGrid>(8, 6);
  for (int y = 0; y < 5; ++y) grid->set(4, y, maps::CellState::Occupied);  // a wall with a gap at the top
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 0}, maps::Cell{7, 0});
  auto inner = std::make_shared<plugin::GridAStar>(ss->getSpaceInformation());
  inner->setName("astar");
  auto timer = std::make_shared<plugin::SolveTimer>(inner);
  EXPECT_EQ(timer->getName(), "astar");
  EXPECT_EQ(timer->lastSolveSeconds(), 0.0);
  // Parameters are the wrapped planner's own: setting one through the timer sets it on the planner.
  ASSERT_TRUE(timer->params().hasParam("weight"));
  EXPECT_TRUE(timer->params().setParam("weight", "2"));
  EXPECT_DOUBLE_EQ(inner->getWeight(), 2.0);
  EXPECT_TRUE(timer->params().setParam("weight", "1"));
  EXPECT_EQ(timer->getSpecs().optimizingPaths, inner->getSpecs().optimizingPaths);

  ss->setPlanner(timer);
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(timer->lastSolveSeconds(), 0.0);
  const maps::SearchResult truth = maps::dijkstra(*grid, {0, 0}, {7, 0});
  EXPECT_NEAR(ss->getSolutionPath().length(), truth.length * grid->resolution(), 1e-9);
  // The planner data are the wrapped planner's, with its expansions property.
  ob::PlannerData data(ss->getSpaceInformation());
  timer->getPlannerData(data);
  ASSERT_EQ(data.properties.count("expansions INTEGER"), 1u);
  EXPECT_GT(std::stoi(data.properties.at("expansions INTEGER")), 0);
  EXPECT_THROW(plugin::SolveTimer(nullptr), std::invalid_argument);
}
