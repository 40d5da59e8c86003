#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/util/Exception.h>

#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/GridGreedy.h"
#include "ompl_dqn/plugin/GridSetup.h"
#include "ompl_dqn/plugin/GridWindow.h"
#include "ompl_dqn/plugin/PlannerFactory.h"

using namespace ompl_dqn;
namespace ob = ompl::base;

TEST(GridWindow, IsInTheFactoryWithItsParameters) {
  auto ss =
      plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(8, 8), maps::Cell{0, 0}, maps::Cell{7, 7});
  const ob::PlannerPtr p = plugin::makePlanner("GridWindow", ss->getSpaceInformation());
  EXPECT_EQ(p->getName(), "GridWindow");
  const auto names = plugin::plannerNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "GridWindow"), names.end());
  EXPECT_EQ(p->params().getParam("radius")->getValue(), "4");
  EXPECT_TRUE(p->params().setParam("radius", "3"));
  EXPECT_TRUE(p->params().setParam("visited_penalty", "0.5"));
  EXPECT_FALSE(p->params().setParam("radius", "0"));
  EXPECT_FALSE(p->params().setParam("visited_penalty", "-1"));
  EXPECT_EQ(p->params().getParam("radius")->getValue(), "3");
  EXPECT_TRUE(p->params().hasParam("fallback"));
  ss->setPlanner(p);
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(ss->getSolutionPath().length(), 7 * maps::kSqrt2, 1e-9);  // straight down the diagonal
}

TEST(GridWindow, SolvesMorePaperWorldsThanGridGreedy) {
  // 200 solvable complex paper worlds, default safeguards for both controls.
  maps::Rng rng(41);
  maps::RandomWorldOptions o = maps::complexWorld();
  o.solvableOnly = true;
  int window = 0, greedy = 0;
  for (int i = 0; i < 200; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(o, rng);
    auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(w.grid), w.start, w.goal);
    ss->setPlanner(std::make_shared<plugin::GridWindow>(ss->getSpaceInformation()));
    window += ss->solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION;
    ss->setPlanner(std::make_shared<plugin::GridGreedy>(ss->getSpaceInformation()));
    greedy += ss->solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION;
  }
  EXPECT_GE(window, 194);  // >= 97 % (issue 11's prototype: 99.2 %)
  EXPECT_GT(window, greedy + 6) << window << " " << greedy;
}
