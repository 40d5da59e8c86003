#include <gtest/gtest.h>

#include "../HandGrid.h"
#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;
using ompl_dqn::test::gridFrom;

namespace {

RolloutOptions plainGreedy() {
  RolloutOptions o;
  o.maskInvalid = false;
  o.avoidRevisits = false;
  return o;
}

}  // namespace

TEST(Rollout, PlainGreedyWalksStraightToAnOpenGoal) {
  maps::OccupancyGrid g(6, 6);
  const RolloutResult r = rollout(g, {0, 0}, {5, 5}, greedyDistanceScores, plainGreedy());
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.steps, 5);
  EXPECT_EQ(r.path.size(), 6u);
  EXPECT_EQ(r.path.back(), (maps::Cell{5, 5}));
}

TEST(Rollout, MaskingAvoidsTheCollisionThatPlainGreedyMakes) {
  // The goal is straight east behind one obstacle cell.
  const maps::OccupancyGrid g = gridFrom({
      ".....",
      "..#..",
      ".....",
  });
  const RolloutResult plain = rollout(g, {0, 1}, {4, 1}, greedyDistanceScores, plainGreedy());
  EXPECT_TRUE(plain.collided);
  EXPECT_FALSE(plain.reached);
  EXPECT_EQ(plain.path.back(), (maps::Cell{1, 1}));  // it stopped in front of the obstacle
  RolloutOptions masked = plainGreedy();
  masked.maskInvalid = true;
  const RolloutResult m = rollout(g, {0, 1}, {4, 1}, greedyDistanceScores, masked);
  EXPECT_TRUE(m.reached);
  EXPECT_FALSE(m.collided);
  EXPECT_GE(m.maskedMoves, 1);
}

TEST(Rollout, RevisitAvoidanceEscapesATrapThatMaskedGreedyLoopsIn) {
  // A cup open to the west; the goal is east of it. Masked greedy oscillates at the bottom of the cup.
  const maps::OccupancyGrid g = gridFrom({
      ".........",
      "....#....",
      "..#.#....",
      "..###....",
      ".........",
  });
  RolloutOptions masked = plainGreedy();
  masked.maskInvalid = true;
  masked.maxSteps = 60;
  const RolloutResult loop = rollout(g, {3, 2}, {7, 2}, greedyDistanceScores, masked);
  EXPECT_FALSE(loop.reached);
  EXPECT_GT(loop.revisits, 20);
  RolloutOptions both = masked;
  both.avoidRevisits = true;
  const RolloutResult out = rollout(g, {3, 2}, {7, 2}, greedyDistanceScores, both);
  EXPECT_TRUE(out.reached);
}

TEST(Rollout, FallbackFindsAPathOnEverySolvableWorld) {
  maps::Rng rng(8);
  RolloutOptions o;
  o.fallback = true;
  o.maxSteps = 10;  // short greedy phase, so that the fallback does the work often
  int solvable = 0, used = 0;
  for (int i = 0; i < 1000; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
    const bool truth = maps::dijkstra(w.grid, w.start, w.goal).solved();
    const RolloutResult r = rollout(w.grid, w.start, w.goal, greedyDistanceScores, o);
    ASSERT_EQ(r.reached, truth) << "world " << i;
    solvable += truth;
    used += r.fallbackUsed;
    if (!r.reached) continue;
    for (std::size_t k = 1; k < r.path.size(); ++k) {
      const int dx = r.path[k].x - r.path[k - 1].x, dy = r.path[k].y - r.path[k - 1].y;
      ASSERT_TRUE(maps::moveAllowed(w.grid, r.path[k - 1], dx, dy)) << "world " << i;
    }
  }
  EXPECT_GT(solvable, 800);
  EXPECT_GT(used, 100);
}

TEST(Rollout, StopsWhenAsked) {
  maps::OccupancyGrid g(50, 50);
  const RolloutResult r = rollout(g, {0, 0}, {49, 49}, greedyDistanceScores, {}, [] { return true; });
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.steps, 0);
}
