#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "../maps/TempDir.h"
#include "ompl_dqn/learning/Trainer.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/DQNPlanner.h"
#include "ompl_dqn/plugin/GridGreedy.h"
#include "ompl_dqn/plugin/GridMotionValidator.h"
#include "ompl_dqn/plugin/GridSetup.h"

using namespace ompl_dqn;
namespace ob = ompl::base;
namespace og = ompl::geometric;

TEST(GridGreedy, FallbackSolvesEverySolvablePaperWorldWithValidPaths) {
  maps::Rng rng(31);
  int solvable = 0;
  for (int i = 0; i < 200; ++i) {
    maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
    const bool truth = maps::dijkstra(w.grid, w.start, w.goal).solved();
    auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(w.grid), w.start, w.goal);
    auto planner = std::make_shared<plugin::GridGreedy>(ss->getSpaceInformation());
    planner->setFallback("search");
    ss->setPlanner(planner);
    const ob::PlannerStatus st = ss->solve(1.0);
    if (!truth) {
      EXPECT_EQ(st, ob::PlannerStatus::APPROXIMATE_SOLUTION) << i;
      continue;
    }
    ++solvable;
    ASSERT_EQ(st, ob::PlannerStatus::EXACT_SOLUTION) << i;
    EXPECT_TRUE(ss->getSolutionPath().check()) << i;
  }
  EXPECT_GT(solvable, 150);
}

TEST(GridGreedy, StatusesParametersAndPlannerData) {
  auto grid = std::make_shared<maps::OccupancyGrid>(6, 6);
  grid->set(0, 0, maps::CellState::Occupied);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 0}, maps::Cell{5, 5});
  auto planner = std::make_shared<plugin::GridGreedy>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_START);
  plugin::setGridStartAndGoal(*ss, {1, 0}, {0, 0});
  EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
  plugin::setGridStartAndGoal(*ss, {1, 0}, {5, 5});
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const double first = ss->getSolutionPath().length();
  EXPECT_TRUE(ss->getSolutionPath().check());
  ob::PlannerData data(ss->getSpaceInformation());
  planner->getPlannerData(data);
  EXPECT_EQ(data.properties.at("steps INTEGER"), "5");
  EXPECT_EQ(data.properties.at("fallback used BOOLEAN"), "0");
  EXPECT_EQ(data.numVertices(), 6u);
  // solve / clear / solve gives the same answer, as OMPL's Benchmark does it.
  ss->clear();
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(ss->getSolutionPath().length(), first);
  // A termination condition that is already true returns at once.
  planner->clear();
  ss->getProblemDefinition()->clearSolutionPaths();
  EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  EXPECT_TRUE(planner->params().hasParam("mask_invalid"));
  EXPECT_TRUE(planner->params().hasParam("avoid_revisits"));
  EXPECT_TRUE(planner->params().hasParam("fallback"));
  EXPECT_THROW(planner->setFallback("pray"), ompl::Exception);
  EXPECT_THROW(planner->setMaxSteps(-1), ompl::Exception);
}

TEST(GridGreedy, ShortenBandReplacesTheDetourWithTheOptimumNearIt) {
  // A wall at x = 4, y in [1, 5], between start (0, 3) and goal (8, 3): the greedy rollout walks east to
  // (3, 3), climbs beside the wall to (3, 6) and goes round its top end: 3 + 3 + 2 + 3 sqrt 2. The optimum
  // climbs diagonally from the start instead: 3 sqrt 2 up to (3, 6), 2 along the top row, 3 sqrt 2 down.
  // Within one cell of the rollout, the climb's diagonal (1, 4) -> (2, 5) is not allowed ((1, 5) is two
  // cells away): 1 + 2 sqrt 2 + 1 to (3, 6), 4 + 5 sqrt 2 in all. Within two, the optimum.
  auto grid = std::make_shared<maps::OccupancyGrid>(9, 7);
  for (int y = 1; y <= 5; ++y) grid->set(4, y, maps::CellState::Occupied);
  const double optimum = 2.0 + 6.0 * maps::kSqrt2;
  ASSERT_NEAR(maps::dijkstra(*grid, {0, 3}, {8, 3}).length, optimum, 1e-12);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 3}, maps::Cell{8, 3});
  auto planner = std::make_shared<plugin::GridGreedy>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const double rolled = ss->getSolutionPath().length();
  EXPECT_NEAR(rolled, 8.0 + 3.0 * maps::kSqrt2, 1e-9);
  ob::PlannerData off(ss->getSpaceInformation());
  planner->getPlannerData(off);
  EXPECT_NEAR(std::stod(off.properties.at("rollout length REAL")), rolled, 1e-6);

  EXPECT_TRUE(planner->params().setParam("shorten_band", "1"));
  EXPECT_EQ(planner->getShortenBand(), 1);
  ss->clear();
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(ss->getSolutionPath().length(), 4.0 + 5.0 * maps::kSqrt2, 1e-9);
  planner->setShortenBand(2);
  ss->clear();
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(ss->getSolutionPath().length(), optimum, 1e-9);
  EXPECT_TRUE(ss->getSolutionPath().check());
  ob::PlannerData on(ss->getSpaceInformation());
  planner->getPlannerData(on);
  EXPECT_NEAR(std::stod(on.properties.at("rollout length REAL")), rolled, 1e-6);  // the rollout's own
  EXPECT_EQ(on.numVertices(), 9u);  // the optimum's cells: 3 diagonal, 2 straight, 3 diagonal moves

  EXPECT_FALSE(planner->params().setParam("shorten_band", "-1"));
  EXPECT_THROW(planner->setShortenBand(65), ompl::Exception);
}

TEST(GridGreedy, PlainGreedyFallsShortWithAnApproximateSolution) {
  auto grid = std::make_shared<maps::OccupancyGrid>(5, 3);
  grid->set(2, 1, maps::CellState::Occupied);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 1}, maps::Cell{4, 1});
  auto planner = std::make_shared<plugin::GridGreedy>(ss->getSpaceInformation());
  planner->setMaskInvalid(false);
  planner->setAvoidRevisits(false);
  ss->setPlanner(planner);
  EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::APPROXIMATE_SOLUTION);  // walks into the obstacle at (2, 1)
  EXPECT_TRUE(ss->getSolutionPath().check());
}

TEST(GridGreedy, PlannerDataSaysWhenTheTerminationConditionStoppedIt) {
  auto grid = std::make_shared<maps::OccupancyGrid>(30, 3);
  auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 1}, maps::Cell{29, 1});
  auto planner = std::make_shared<plugin::GridGreedy>(ss->getSpaceInformation());
  planner->setFallback("search");
  ss->setPlanner(planner);
  ss->setup();
  ob::PlannerData data(ss->getSpaceInformation());
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  planner->getPlannerData(data);
  EXPECT_EQ(data.properties.at("stopped BOOLEAN"), "0");
  // Stopped after a few steps: an approximate solution that the time limit, not the method, cut short.
  planner->clear();
  ss->getProblemDefinition()->clearSolutionPaths();
  int polls = 0;
  EXPECT_EQ(planner->solve(ob::PlannerTerminationCondition([&] { return ++polls > 5; })),
            ob::PlannerStatus::APPROXIMATE_SOLUTION);
  ob::PlannerData stopped(ss->getSpaceInformation());
  planner->getPlannerData(stopped);
  EXPECT_EQ(stopped.properties.at("stopped BOOLEAN"), "1");
}

TEST(GridGreedy, WorksWithAForeignValidityCheckerOverCircles) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  og::SimpleSetup ss(space);
  // Three discs between the start and the goal.
  ss.setStateValidityChecker([](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    const double c[3][3] = {{5, 5, 1.5}, {3, 7, 1.0}, {7, 3, 1.0}};
    for (const auto& d : c)
      if (std::hypot(v->values[0] - d[0], v->values[1] - d[1]) < d[2]) return false;
    return true;
  });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.001);
  ob::ScopedState<> a(space), b(space);
  a[0] = 1.1;
  a[1] = 1.3;
  b[0] = 8.9;
  b[1] = 8.7;
  ss.setStartAndGoalStates(a, b);
  auto planner = std::make_shared<plugin::GridGreedy>(ss.getSpaceInformation());
  planner->setCellSize(0.25);
  planner->setFallback("search");
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss.getSolutionPath().check());
}

TEST(GridGreedy, ACheckerSetBetweenSolvesIsAskedAfreshNotItsPredecessorsCells) {
  // Solved once with a foreign checker that finds everything free, the planner holds that checker's cells
  // (20 x 20 of 0.5 m). A checker set since, without clear(), is asked again: one with a wall gets a path
  // round the wall, and the grid's own of another shape (40 x 40 of 0.25 m, the goal's cell outside the
  // first one's) is planned on.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  og::SimpleSetup ss(space);
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(0.001);
  ob::ScopedState<> a(space), b(space);
  a[0] = 1.1;
  a[1] = 5.1;
  b[0] = 9.6;
  b[1] = 5.1;
  ss.setStartAndGoalStates(a, b);
  auto planner = std::make_shared<plugin::GridGreedy>(ss.getSpaceInformation());
  planner->setCellSize(0.5);
  planner->setFallback("search");
  ss.setPlanner(planner);
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  const auto wall = [](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return !(v->values[0] >= 4.5 && v->values[0] < 5.5 && v->values[1] < 9.0);
  };
  ss.setStateValidityChecker(wall);
  ss.getProblemDefinition()->clearSolutionPaths();
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss.getSolutionPath().check());
  for (const ob::State* st : ss.getSolutionPath().getStates()) EXPECT_TRUE(wall(st));
  auto grid = std::make_shared<maps::OccupancyGrid>(40, 40, 0.25);
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
  si->setStateValidityChecker(std::make_shared<plugin::GridStateValidityChecker>(si, grid));
  ss.getProblemDefinition()->clearSolutionPaths();
  ASSERT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss.getSolutionPath().check());
}

TEST(GridGreedy, AForeignSpaceTooLargeForCellSizeIsRefusedBeforeAllocating) {
  for (const double side : {20000.0, 1e9}) {  // 20 km at 0.1 m: 4e10 cells; 1e9 m overflowed int
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, side);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker([](const ob::State*) { return true; });
    ob::ScopedState<> a(space), b(space);
    a[0] = a[1] = 1.0;
    b[0] = b[1] = 2.0;
    ss.setStartAndGoalStates(a, b);
    auto planner = std::make_shared<plugin::GridGreedy>(ss.getSpaceInformation());
    ss.setPlanner(planner);
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::ABORT) << side;
    planner->setCellSize(side / 1000.0);  // a million cells: allowed
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION) << side;
  }
}

TEST(DQNPlanner, LoadsTheModelOnceAndRejectsBadOnes) {
  TempDir dir;
  learning::TrainerConfig c = learning::TrainerConfig::paperWorlds();
  c.episodes = 30;
  c.maps.pool = 10;
  c.warmup = 50;
  c.bufferCapacity = 500;
  c.batchSize = 16;
  c.agent.hidden = {16, 16};
  c.evalEvery = 0;
  c.output = dir.file("tiny.model");
  learning::Trainer(c).run();

  maps::Rng rng(3);
  maps::RandomWorldOptions o = maps::complexWorld();
  o.solvableOnly = true;
  maps::RandomWorld w = maps::generateRandomWorld(o, rng);
  auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(w.grid), w.start, w.goal);
  auto planner = std::make_shared<plugin::DQNPlanner>(ss->getSpaceInformation());
  ss->setPlanner(planner);
  EXPECT_THROW(ss->setup(), ompl::Exception);  // no model yet
  EXPECT_THROW(planner->setModel(dir.write("bad.model", "not a model")), ompl::Exception);
  EXPECT_TRUE(planner->params().setParam("model", dir.file("tiny.model")));
  EXPECT_TRUE(planner->params().setParam("fallback", "search"));
  // OMPL's ParamSet convention: a bad value makes setParam return false and leaves the parameter as it was;
  // nothing is thrown (the C++ setters still throw for direct callers).
  EXPECT_FALSE(planner->params().setParam("fallback", "bogus"));
  EXPECT_EQ(planner->getFallback(), "search");
  EXPECT_FALSE(planner->params().setParam("fallback_weight", "0.5"));
  EXPECT_FALSE(planner->params().setParam("max_steps", "many"));
  EXPECT_FALSE(planner->params().setParam("model", dir.file("missing.model")));
  EXPECT_FALSE(planner->params().setParam("cell_size", "-1"));
  // Not a number: OMPL's conversion of a real throws std::runtime_error, which is refused the same way.
  EXPECT_FALSE(planner->params().setParam("fallback_weight", "heavy"));
  EXPECT_FALSE(planner->params().setParam("cell_size", "wide"));
  EXPECT_EQ(planner->getFallbackWeight(), 1.5);
  EXPECT_THROW(planner->setFallback("bogus"), ompl::Exception);
  ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(ss->getSolutionPath().check());
  ss->clear();  // keeps the model
  EXPECT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
  // The paper's model has no window prior: its correction scale stays 1. A scale set first refuses the
  // model, and the planner keeps none.
  EXPECT_FALSE(planner->params().setParam("correction_scale", "0.5"));
  EXPECT_EQ(planner->getCorrectionScale(), 1.0);
  auto scaled = std::make_shared<plugin::DQNPlanner>(ss->getSpaceInformation());
  scaled->setCorrectionScale(0.5);
  EXPECT_THROW(scaled->setModel(dir.file("tiny.model")), ompl::Exception);
  EXPECT_EQ(scaled->getModel(), "");
}

TEST(GridGreedy, AsksTheGridMotionValidatorOnlyForTheSegmentsOffCellCentres) {
  // On the grid's own exact motion validator, the moves between cell centres are the grid's allowed moves:
  // of the path (0, 3) -> (8, 3) round a wall, only the segment from the start state and the one to the goal
  // state are checked. With another validator (OMPL's discrete one, or a class derived from the grid's, which
  // may add checks of its own) every segment is, and the path is the same.
  struct Derived : plugin::GridMotionValidator {
    using GridMotionValidator::GridMotionValidator;
  };
  auto grid = std::make_shared<maps::OccupancyGrid>(10, 8);
  for (int y = 1; y <= 5; ++y) grid->set(4, y, maps::CellState::Occupied);
  for (const int kind : {0, 1, 2}) {
    const bool own = kind == 0;
    auto ss = plugin::makeGridSetup(grid, maps::Cell{0, 3}, maps::Cell{8, 3});
    const ob::SpaceInformationPtr& si = ss->getSpaceInformation();
    if (kind == 1) {
      si->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(si));
      si->setStateValidityCheckingResolution(0.001);
    }
    if (kind == 2)
      si->setMotionValidator(std::make_shared<Derived>(
          si,
          std::dynamic_pointer_cast<const plugin::GridStateValidityChecker>(si->getStateValidityChecker())));
    ss->setPlanner(std::make_shared<plugin::GridGreedy>(si));
    ss->setup();
    ASSERT_EQ(ss->solve(1.0), ob::PlannerStatus::EXACT_SOLUTION) << kind;
    const std::size_t segments = ss->getSolutionPath().getStateCount() - 1;
    ASSERT_GT(segments, 2u);
    const unsigned checked =
        si->getMotionValidator()->getValidMotionCount() + si->getMotionValidator()->getInvalidMotionCount();
    EXPECT_EQ(checked, own ? 2u : segments) << kind;
    EXPECT_TRUE(ss->getSolutionPath().check()) << kind;
  }
}
