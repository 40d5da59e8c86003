#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Exception.h>

#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/GridAStar.h"
#include "ompl_dqn/plugin/GridDijkstra.h"
#include "ompl_dqn/plugin/GridSetup.h"

using namespace ompl_dqn;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

template <typename P>
ob::PlannerStatus solveWith(og::SimpleSetup& ss, double time = 1.0) {
  ss.clear();
  ss.setPlanner(std::make_shared<P>(ss.getSpaceInformation()));
  return ss.solve(time);
}

}  // namespace

TEST(GridPlanners, OptimalLengthOnRandomWorldsAndPathsPassCheck) {
  maps::Rng rng(21);
  maps::RandomWorldOptions o = maps::complexWorld();
  o.resolution = 0.5;
  int solvable = 0;
  for (int i = 0; i < 50; ++i) {
    maps::RandomWorld w = maps::generateRandomWorld(o, rng);
    const maps::SearchResult truth = maps::dijkstra(w.grid, w.start, w.goal);
    auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(w.grid), w.start, w.goal);
    for (const auto& status : {solveWith<plugin::GridDijkstra>(*ss), solveWith<plugin::GridAStar>(*ss)}) {
      if (!truth.solved()) {
        EXPECT_EQ(status, ob::PlannerStatus::ABORT);
        continue;
      }
      ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    }
    if (!truth.solved()) continue;
    ++solvable;
    for (int which = 0; which < 2; ++which) {
      which == 0 ? solveWith<plugin::GridDijkstra>(*ss) : solveWith<plugin::GridAStar>(*ss);
      og::PathGeometric& path = ss->getSolutionPath();
      EXPECT_TRUE(path.check());
      EXPECT_NEAR(path.length(), truth.length * 0.5, 1e-9);
      EXPECT_EQ(path.getStateCount(), truth.path.size());
    }
  }
  EXPECT_GT(solvable, 35);
}

TEST(GridPlanners, ExactStartAndGoalStatesEndThePath) {
  auto grid = std::make_shared<maps::OccupancyGrid>(5, 5);
  auto ss = plugin::makeGridSetup(grid);
  ob::ScopedState<> s(ss->getStateSpace()), g(ss->getStateSpace());
  s[0] = 0.1;
  s[1] = 0.9;
  g[0] = 4.95;
  g[1] = 3.2;
  ss->setStartAndGoalStates(s, g);
  ASSERT_EQ(solveWith<plugin::GridAStar>(*ss), ob::PlannerStatus::EXACT_SOLUTION);
  og::PathGeometric& path = ss->getSolutionPath();
  EXPECT_TRUE(path.check());
  EXPECT_EQ(path.getState(0)->as<ob::RealVectorStateSpace::StateType>()->values[0], 0.1);
  EXPECT_EQ(path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>()->values[1],
            3.2);
}

TEST(GridPlanners, BlockedOrOutsideEndpoints) {
  auto grid = std::make_shared<maps::OccupancyGrid>(4, 4);
  grid->set(0, 0, maps::CellState::Occupied);
  grid->set(3, 3, maps::CellState::Unknown);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 0}, maps::Cell{2, 2});
  EXPECT_EQ(solveWith<plugin::GridDijkstra>(*ss), ob::PlannerStatus::INVALID_START);
  plugin::setGridStartAndGoal(*ss, {1, 1}, {3, 3});
  EXPECT_EQ(solveWith<plugin::GridAStar>(*ss), ob::PlannerStatus::INVALID_GOAL);
  plugin::setGridStartAndGoal(*ss, {1, 1}, {2, 2});
  EXPECT_EQ(solveWith<plugin::GridAStar>(*ss), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(GridPlanners, HonourTheTerminationCondition) {
  auto grid = std::make_shared<maps::OccupancyGrid>(300, 300);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 0}, maps::Cell{299, 299});
  auto planner = std::make_shared<plugin::GridDijkstra>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  ss->setup();
  EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  EXPECT_EQ(planner->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(GridPlanners, PlannerDataAndParameters) {
  auto grid = std::make_shared<maps::OccupancyGrid>(6, 3);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 0}, maps::Cell{5, 0});
  auto planner = std::make_shared<plugin::GridAStar>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(ss->getSpaceInformation());
  planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), 6u);
  EXPECT_EQ(data.numEdges(), 5u);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_EQ(data.numGoalVertices(), 1u);
  EXPECT_EQ(data.properties.at("path cells INTEGER"), "6");
  EXPECT_TRUE(planner->params().hasParam("weight"));
  EXPECT_TRUE(planner->params().setParam("weight", "2.5"));
  EXPECT_DOUBLE_EQ(planner->getWeight(), 2.5);
  EXPECT_FALSE(planner->params().setParam("weight", "0.5"));  // OMPL's convention: false, no exception
  EXPECT_DOUBLE_EQ(planner->getWeight(), 2.5);
  EXPECT_THROW(planner->setWeight(0.5), ompl::Exception);
}

TEST(GridPlanners, SetupRejectsForeignValidityCheckers) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  auto planner = std::make_shared<plugin::GridDijkstra>(ss.getSpaceInformation());
  ss.setPlanner(planner);
  EXPECT_THROW(ss.setup(), ompl::Exception);
}
