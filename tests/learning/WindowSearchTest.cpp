#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>

#include "../HandGrid.h"
#include "ompl_dqn/learning/ExactCost.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;
using ompl_dqn::test::gridFrom;

namespace {

int bestAction(const float scores[kActions]) {
  return static_cast<int>(std::max_element(scores, scores + kActions) - scores);
}

RolloutOptions maskedOnly() {
  RolloutOptions o;
  o.avoidRevisits = false;
  o.maxSteps = 60;
  return o;
}

// A cup open to the west; the goal is east of it (RolloutTest's trap).
maps::OccupancyGrid cup() {
  return gridFrom({
      ".........",
      "....#....",
      "..#.#....",
      "..###....",
      ".........",
  });
}

}  // namespace

TEST(WindowSearch, FirstMoveIsDijkstrasOnMapsInsideTheWindow) {
  // 4 x 4 maps with radius 4: from every cell the window holds the whole map inside its border, the goal is
  // the only target, and the scores are minus the exact cost of each move.
  maps::Rng rng(3);
  maps::RandomWorldOptions o;
  o.width = o.height = 4;
  o.obstacles = 4;
  WindowSearchScorer window(4);
  maps::GridSearch search;
  std::vector<double> ctg;
  int checked = 0;
  for (int k = 0; k < 30; ++k) {
    const maps::RandomWorld w = maps::generateRandomWorld(o, rng);
    for (std::size_t gi = 0; gi < w.grid.size(); ++gi) {
      const maps::Cell goal = w.grid.cellOf(gi);
      if (!w.grid.isFree(goal)) continue;
      search.costToGo(w.grid, goal, ctg);
      const std::vector<std::uint16_t> visits(w.grid.size(), 0);
      for (std::size_t si = 0; si < w.grid.size(); ++si) {
        const maps::Cell start = w.grid.cellOf(si);
        if (start == goal || !std::isfinite(ctg[si]) || !w.grid.isFree(start)) continue;
        float s[kActions];
        window(w.grid, start, goal, visits, s);
        double c[kActions];
        moveCosts(w.grid, ctg, start, c);
        for (int a = 0; a < kActions; ++a) EXPECT_FLOAT_EQ(s[a], static_cast<float>(-c[a]));
        EXPECT_TRUE(optimalMoves(w.grid, ctg, start, 1e-6) & (1u << bestAction(s)));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 3000);
}

TEST(WindowSearch, BorderTargetsAddTheOctileDistanceToAFarGoal) {
  // Open 20 x 1 corridor, radius 2: the best target is the east border cell (4, 0), 2 cells away and 15 from
  // the goal; the best path that starts west steps back through the agent to it (1 + 3 + 15), which beats
  // the west border cell (2 + 19).
  maps::OccupancyGrid g(20, 1);
  WindowSearchScorer window(2);
  const std::vector<std::uint16_t> visits(g.size(), 0);
  float s[kActions];
  window(g, {2, 0}, {19, 0}, visits, s);
  EXPECT_FLOAT_EQ(s[2], -(2.0f + 15.0f));                    // E
  EXPECT_FLOAT_EQ(s[6], -(1.0f + 3.0f + 15.0f));             // W
  EXPECT_EQ(s[0], -std::numeric_limits<float>::infinity());  // N: outside
}

TEST(WindowSearch, VisitedPenaltyIsPaidPerVisitInsideTheSearch) {
  maps::OccupancyGrid g(20, 1);
  std::vector<std::uint16_t> visits(g.size(), 0);
  visits[g.index(3, 0)] = 2;
  WindowSearchScorer window(2, 0.5);
  float s[kActions];
  window(g, {2, 0}, {19, 0}, visits, s);
  EXPECT_FLOAT_EQ(s[2], -(2.0f + 2 * 0.5f + 15.0f));
  EXPECT_THROW(WindowSearchScorer(0), std::invalid_argument);
  EXPECT_THROW(WindowSearchScorer(4, -1.0), std::invalid_argument);
}

TEST(WindowSearch, SolvesTheCupWhereMaskedGreedyLoops) {
  const maps::OccupancyGrid g = cup();
  const RolloutResult greedy = rollout(g, {3, 2}, {7, 2}, greedyDistanceScores, maskedOnly());
  EXPECT_FALSE(greedy.reached);
  const RolloutResult window = rollout(g, {3, 2}, {7, 2}, WindowSearchScorer(4), maskedOnly());
  ASSERT_TRUE(window.reached);
  EXPECT_EQ(window.revisits, 0);
  // Out of the cup's mouth, over the top, down to the goal: the optimal length.
  double length = 0.0;
  for (std::size_t k = 1; k < window.path.size(); ++k)
    length += maps::octileDistance(window.path[k - 1], window.path[k]);
  EXPECT_NEAR(length, maps::dijkstra(g, {3, 2}, {7, 2}).length, 1e-9);
}
