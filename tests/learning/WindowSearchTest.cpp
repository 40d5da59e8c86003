#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <queue>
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

// The scorer as first written, kept as the reference of the bucketed one: a multi-source Dijkstra backwards
// from the targets over the whole window, on a binary heap of (cost, cell) with duplicate entries.
void referenceScores(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                     const std::vector<std::uint16_t>& visits, int r, double penalty,
                     float scores[kActions]) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int side = 2 * r + 1, ps = side + 2;
  const std::size_t n = static_cast<std::size_t>(ps) * ps;
  std::vector<double> cost(n, kInf), entering(n, 0.0);
  std::vector<std::uint8_t> isFree(n, 0), closed(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
  for (int v = 0; v < side; ++v)
    for (int u = 0; u < side; ++u) {
      const int k = (u + 1) + (v + 1) * ps;
      const maps::Cell c{agent.x + u - r, agent.y + v - r};
      isFree[k] = grid.isFree(c);
      if (!isFree[k]) continue;
      entering[k] = penalty * visits[grid.index(c.x, c.y)];
      if (u == 0 || v == 0 || u == side - 1 || v == side - 1 || c == goal) {
        cost[k] = c == goal ? 0.0 : maps::octileDistance(c, goal);
        open.push({cost[k], k});
      }
    }
  int offset[kActions];
  for (int a = 0; a < kActions; ++a) offset[a] = maps::kMoveDx[a] + maps::kMoveDy[a] * ps;
  const auto step = [&](int k, int a) {
    if (!isFree[k + offset[a]]) return kInf;
    if (!(a & 1)) return 1.0;
    return isFree[k + maps::kMoveDx[a]] && isFree[k + maps::kMoveDy[a] * ps] ? maps::kSqrt2 : kInf;
  };
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.second]) continue;
    closed[e.second] = 1;
    const double base = e.first + entering[e.second];
    for (int a = 0; a < kActions; ++a) {
      const int m = e.second + offset[a];
      const double d = step(e.second, a);
      if (closed[m] || d == kInf || base + d >= cost[m]) continue;
      cost[m] = base + d;
      open.push({cost[m], m});
    }
  }
  const int centre = (r + 1) + (r + 1) * ps;
  for (int a = 0; a < kActions; ++a) {
    const double d = step(centre, a);
    const int m = centre + offset[a];
    scores[a] = d == kInf ? -std::numeric_limits<float>::infinity()
                          : static_cast<float>(-(d + entering[m] + cost[m]));
  }
}

}  // namespace

TEST(WindowSearch, ScoresEqualTheReferenceSearchBitForBit) {
  // Random grids (sizes 1..48, obstacle densities 0..60 %), radii 1..6 and 32, penalties with inexact
  // binary sums (0.3), visit counts from none to thousands (costs far past the buckets' span), goals inside
  // the window, on its border, elsewhere on the map, blocked and far outside it; agents anywhere, the map's
  // edges included.
  maps::Rng rng(12);
  const double penalties[] = {0.0, 0.5, 1.0, 0.3};
  const int radii[] = {1, 2, 3, 4, 4, 4, 5, 6, 32};
  int compared = 0, finite = 0;
  for (int g = 0; g < 400; ++g) {
    const int w = 1 + static_cast<int>(maps::uniformBelow(rng, 48)),
              h = 1 + static_cast<int>(maps::uniformBelow(rng, 48));
    maps::OccupancyGrid grid(w, h);
    const std::uint64_t density = maps::uniformBelow(rng, 61);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (maps::uniformBelow(rng, 100) < density) grid.set(x, y, maps::CellState::Occupied);
    std::vector<std::uint16_t> visits(grid.size(), 0);
    const std::uint64_t visitKind = maps::uniformBelow(rng, 3);
    for (auto& v : visits)
      v = visitKind == 0 ? 0
                         : static_cast<std::uint16_t>(visitKind == 1 ? maps::uniformBelow(rng, 4)
                                                                     : maps::uniformBelow(rng, 4000));
    const int r = radii[maps::uniformBelow(rng, std::size(radii))];
    const double penalty = penalties[maps::uniformBelow(rng, std::size(penalties))];
    WindowSearchScorer window(r, penalty);
    for (int q = 0; q < 25; ++q) {
      const maps::Cell agent{static_cast<int>(maps::uniformBelow(rng, w)),
                             static_cast<int>(maps::uniformBelow(rng, h))};
      maps::Cell goal;
      switch (maps::uniformBelow(rng, 4)) {
        case 0:  // near the agent: inside the window or on its border
          goal = {agent.x + static_cast<int>(maps::uniformBelow(rng, 2 * r + 1)) - r,
                  agent.y + static_cast<int>(maps::uniformBelow(rng, 2 * r + 1)) - r};
          break;
        case 1:
          goal = {agent.x + r, agent.y - r};
          break;
        case 2:  // anywhere on the map
          goal = {static_cast<int>(maps::uniformBelow(rng, w)), static_cast<int>(maps::uniformBelow(rng, h))};
          break;
        default:  // far outside it
          goal = {5000 + static_cast<int>(maps::uniformBelow(rng, 100)), -3000};
      }
      float expected[kActions], actual[kActions];
      referenceScores(grid, agent, goal, visits, r, penalty, expected);
      window(grid, agent, goal, visits, actual);
      for (int a = 0; a < kActions; ++a) {
        EXPECT_EQ(std::memcmp(&expected[a], &actual[a], sizeof(float)), 0)
            << "grid " << g << " agent (" << agent.x << ", " << agent.y << ") goal (" << goal.x << ", "
            << goal.y << ") radius " << r << " penalty " << penalty << " move " << a << ": " << expected[a]
            << " vs " << actual[a];
        finite += std::isfinite(expected[a]);
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 400 * 25);
  EXPECT_GT(finite, 20000);  // most moves are scored, not only blocked ones
}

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
  EXPECT_THROW(WindowSearchScorer(4, 2e6), std::invalid_argument);
  EXPECT_THROW(WindowSearchScorer(4, std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_NO_THROW(WindowSearchScorer(4, WindowSearchScorer::kMaxVisitedPenalty));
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
