#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>

#include "ompl_dqn/plugin/GridSetup.h"
#include "ompl_dqn/plugin/PlannerFactory.h"

using namespace ompl_dqn;
namespace ob = ompl::base;

TEST(PlannerFactory, NamesMatchCaseInsensitivelyWithOmplsSpellings) {
  EXPECT_EQ(plugin::canonicalPlannerName("rrtconnect"), "RRTConnect");
  EXPECT_EQ(plugin::canonicalPlannerName("RRTCONNECT"), "RRTConnect");
  EXPECT_EQ(plugin::canonicalPlannerName("PRM*"), "PRMstar");
  EXPECT_EQ(plugin::canonicalPlannerName("LazyPRM*"), "LazyPRMstar");
  EXPECT_EQ(plugin::canonicalPlannerName("RRT#"), "RRTsharp");
  EXPECT_EQ(plugin::canonicalPlannerName("InformedRRT*"), "InformedRRTstar");
  EXPECT_EQ(plugin::canonicalPlannerName("BIT*"), "BITstar");
  EXPECT_EQ(plugin::canonicalPlannerName("ABIT*"), "ABITstar");
  EXPECT_EQ(plugin::canonicalPlannerName("AIT*"), "AITstar");
  EXPECT_EQ(plugin::canonicalPlannerName("FMT*"), "FMT");
  EXPECT_EQ(plugin::canonicalPlannerName("BFMT*"), "BFMT");
  EXPECT_EQ(plugin::canonicalPlannerName("kpiece"), "KPIECE1");
  EXPECT_EQ(plugin::canonicalPlannerName("lbkpiece"), "LBKPIECE1");
  EXPECT_EQ(plugin::canonicalPlannerName("gridastar"), "GridAStar");
  EXPECT_FALSE(plugin::canonicalPlannerName("RRTConnects").has_value());
  EXPECT_FALSE(plugin::canonicalPlannerName("").has_value());
  const auto names = plugin::plannerNames();
  EXPECT_EQ(names.size(), 40u);
  for (const std::string& n : plugin::defaultBenchmarkPlanners())
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(PlannerFactory, AnUnknownNameListsTheKnownOnes) {
  auto ss =
      plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(4, 4), maps::Cell{0, 0}, maps::Cell{3, 3});
  try {
    plugin::makePlanner("RRTConect", ss->getSpaceInformation());
    FAIL() << "no exception";
  } catch (const ompl::Exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown planner 'RRTConect'"), std::string::npos) << what;
    EXPECT_NE(what.find("RRTConnect, RRTstar"), std::string::npos) << what;
    EXPECT_NE(what.find("KPIECE1"), std::string::npos) << what;
  }
}

TEST(PlannerFactory, EveryPlannerByNameSolvesAnOpenGridInSimpleSetup) {
  // A 12 x 12 map with one wall and a wide gap within the window of the local planners (GridGreedy,
  // GridWindow): every planner, sampling or not, finds an exact, valid path within its time.
  ompl::RNG::setSeed(3);
  auto grid = std::make_shared<maps::OccupancyGrid>(12, 12);
  for (int y = 0; y < 4; ++y) grid->set(6, y, maps::CellState::Occupied);
  for (const std::string& name : plugin::plannerNames()) {
    auto ss = plugin::makeGridSetup(grid, maps::Cell{1, 1}, maps::Cell{10, 1});
    const ob::PlannerPtr p = plugin::makePlanner(name, ss->getSpaceInformation());
    ss->setPlanner(p);
    const ob::PlannerStatus status = ss->solve(0.5);
    EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << name << ": " << status.asString();
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      EXPECT_TRUE(ss->getSolutionPath().check()) << name;
    }
  }
}
