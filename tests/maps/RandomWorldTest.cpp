#include <gtest/gtest.h>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn::maps;

TEST(RandomWorld, PaperWorldsHaveTheirObstacleCountAndFreeCorners) {
  Rng rng(1);
  for (const RandomWorldOptions& o : {complexWorld(), simpleWorld()}) {
    const RandomWorld w = generateRandomWorld(o, rng);
    EXPECT_EQ(w.grid.width(), 20);
    EXPECT_EQ(w.grid.height(), 20);
    EXPECT_EQ(w.grid.count(CellState::Occupied), static_cast<std::size_t>(o.obstacles));
    EXPECT_EQ(w.start, (Cell{0, 19}));  // top-left, north up
    EXPECT_EQ(w.goal, (Cell{19, 0}));   // bottom-right
    EXPECT_TRUE(w.grid.isFree(w.start));
    EXPECT_TRUE(w.grid.isFree(w.goal));
  }
}

TEST(RandomWorld, SameSeedSameWorldDifferentSeedDifferentWorld) {
  Rng a(42), b(42), c(43);
  const RandomWorld wa = generateRandomWorld(complexWorld(), a);
  EXPECT_EQ(wa.grid, generateRandomWorld(complexWorld(), b).grid);
  EXPECT_NE(wa.grid, generateRandomWorld(complexWorld(), c).grid);
}

TEST(RandomWorld, SolvableOnlyWorldsAreSolvable) {
  Rng rng(5);
  RandomWorldOptions o = complexWorld();
  o.solvableOnly = true;
  int redraws = 0;
  for (int i = 0; i < 100; ++i) {
    const RandomWorld w = generateRandomWorld(o, rng);
    EXPECT_TRUE(dijkstra(w.grid, w.start, w.goal).solved());
    redraws += w.attempts - 1;
  }
  EXPECT_GT(redraws, 0);  // about one complex world in ten is unsolvable
}

TEST(RandomWorld, RejectsImpossibleRequests) {
  Rng rng(1);
  RandomWorldOptions o;
  o.obstacles = 399;
  EXPECT_THROW(generateRandomWorld(o, rng), InvalidArgument);
  o.obstacles = 398;  // everything but start and goal: never solvable
  o.solvableOnly = true;
  o.maxAttempts = 3;
  EXPECT_THROW(generateRandomWorld(o, rng), InvalidArgument);
  o.width = 1;
  EXPECT_THROW(generateRandomWorld(o, rng), InvalidArgument);
}

TEST(RandomWorld, UniformBelowStaysInRangeAndCoversIt) {
  Rng rng(9);
  std::vector<int> hits(7, 0);
  for (int i = 0; i < 7000; ++i) ++hits[uniformBelow(rng, 7)];
  for (int h : hits) EXPECT_NEAR(h, 1000, 150);
}
