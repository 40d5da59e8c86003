#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/GridSegment.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/GridSetup.h"

using namespace ompl_dqn;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

std::shared_ptr<const maps::OccupancyGrid> world(std::uint64_t seed, maps::Cell* start, maps::Cell* goal) {
  maps::Rng rng(seed);
  maps::RandomWorldOptions o = maps::complexWorld();
  o.solvableOnly = true;
  o.resolution = 0.25;
  maps::RandomWorld w = maps::generateRandomWorld(o, rng);
  *start = w.start;
  *goal = w.goal;
  return std::make_shared<const maps::OccupancyGrid>(std::move(w.grid));
}

}  // namespace

TEST(GridSetup, SpaceMatchesTheGridAndCheckerIsExposed) {
  maps::Cell s, g;
  auto grid = world(1, &s, &g);
  auto ss = plugin::makeGridSetup(grid, s, g);
  const auto* space = ss->getStateSpace()->as<ob::RealVectorStateSpace>();
  EXPECT_DOUBLE_EQ(space->getBounds().high[0], 5.0);
  EXPECT_DOUBLE_EQ(space->getBounds().high[1], 5.0);
  EXPECT_EQ(&plugin::gridCheckerOf(*ss).grid(), grid.get());
  ob::ScopedState<> st(ss->getStateSpace());
  const maps::WorldPoint c = grid->cellCenter(s);
  st[0] = c.x;
  st[1] = c.y;
  EXPECT_TRUE(ss->getSpaceInformation()->isValid(st.get()));
}

TEST(GridSetup, MotionValidatorClosesPinches) {
  auto grid = std::make_shared<maps::OccupancyGrid>(2, 2);
  grid->set(1, 0, maps::CellState::Occupied);
  grid->set(0, 1, maps::CellState::Occupied);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 0}, maps::Cell{1, 1});
  ss->setup();
  const auto si = ss->getSpaceInformation();
  ob::ScopedState<> a(si), b(si);
  a[0] = 0.5;
  a[1] = 0.5;
  b[0] = 1.5;
  b[1] = 1.5;
  EXPECT_TRUE(si->isValid(a.get()));
  EXPECT_TRUE(si->isValid(b.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
  std::pair<ob::State*, double> last(si->allocState(), 0.0);
  EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
  EXPECT_LT(last.second, 0.5);
  EXPECT_TRUE(si->isValid(last.first));
  si->freeState(last.first);
  // RRTConnect cannot slip through: with OMPL's sampled checking it would.
  ompl::RNG::setSeed(3);
  ss->setPlanner(std::make_shared<og::RRTConnect>(si));
  EXPECT_FALSE(ss->solve(0.05) == ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(GridSetup, SampledPlannersReturnPathsThatPassCheck) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(12);
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    maps::Cell s, g;
    auto grid = world(seed, &s, &g);
    auto ss = plugin::makeGridSetup(grid, s, g);
    const auto si = ss->getSpaceInformation();
    for (const ob::PlannerPtr& planner :
         std::vector<ob::PlannerPtr>{std::make_shared<og::RRTConnect>(si), std::make_shared<og::RRT>(si),
                                     std::make_shared<og::PRM>(si)}) {
      ss->clear();
      ss->setPlanner(planner);
      const ob::PlannerStatus st = ss->solve(1.0);
      ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << planner->getName() << " world " << seed;
      og::PathGeometric& path = ss->getSolutionPath();
      EXPECT_TRUE(path.check()) << planner->getName() << " world " << seed;
      for (std::size_t i = 1; i < path.getStateCount(); ++i)
        EXPECT_TRUE(maps::segmentFree(*grid, plugin::toWorld(path.getState(i - 1)),
                                      plugin::toWorld(path.getState(i))));
      // No path is shorter than the straight line (any-angle paths may beat the 8-connected optimum).
      const maps::WorldPoint a = grid->cellCenter(s), b = grid->cellCenter(g);
      EXPECT_GE(path.length() + 1e-9, std::hypot(b.x - a.x, b.y - a.y));
    }
  }
}
