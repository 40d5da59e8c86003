#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../HandGrid.h"
#include "ompl_dqn/learning/ExactCost.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;
using ompl_dqn::test::gridFrom;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kS2 = maps::kSqrt2;

maps::OccupancyGrid wallMap() {
  return gridFrom({
      "....",  // y = 3
      ".#..",  // y = 2
      ".#..",  // y = 1
      ".#.G",  // y = 0
  });
}
}  // namespace

TEST(ExactCost, CostToGoOnAHandMapHasItsExactValues) {
  // Goal G at (3, 0); the wall at x = 1 forces the way round its top, where the corner rule forbids the
  // diagonals (0, 3) -> (1, 2)... and (1, 3) -> (2, 2) (they would cut the wall's top cell (1, 2)).
  const maps::OccupancyGrid g = wallMap();
  maps::GridSearch search;
  std::vector<double> ctg;
  search.costToGo(g, {3, 0}, ctg);
  EXPECT_DOUBLE_EQ(ctg[g.index(3, 0)], 0.0);
  EXPECT_DOUBLE_EQ(ctg[g.index(2, 0)], 1.0);
  EXPECT_DOUBLE_EQ(ctg[g.index(2, 1)], kS2);
  EXPECT_DOUBLE_EQ(ctg[g.index(2, 2)], 1.0 + kS2);
  EXPECT_DOUBLE_EQ(ctg[g.index(3, 3)], 3.0);
  EXPECT_DOUBLE_EQ(ctg[g.index(2, 3)], 2.0 + kS2);
  EXPECT_DOUBLE_EQ(ctg[g.index(1, 3)], 3.0 + kS2);  // E, not the corner-cutting SE
  EXPECT_DOUBLE_EQ(ctg[g.index(0, 3)], 4.0 + kS2);
  EXPECT_DOUBLE_EQ(ctg[g.index(0, 2)], 5.0 + kS2);
  EXPECT_DOUBLE_EQ(ctg[g.index(0, 0)], 7.0 + kS2);
  EXPECT_EQ(ctg[g.index(1, 1)], kInf);  // a wall cell
  // A goal on a wall: nothing reaches it.
  search.costToGo(g, {1, 0}, ctg);
  EXPECT_EQ(*std::min_element(ctg.begin(), ctg.end()), kInf);
}

TEST(ExactCost, MoveCostsAndOptimalMovesAtACell) {
  const maps::OccupancyGrid g = wallMap();
  maps::GridSearch search;
  std::vector<double> ctg;
  search.costToGo(g, {3, 0}, ctg);
  double c[kActions];
  moveCosts(g, ctg, {0, 3}, c);  // top-left corner: only E and S lead anywhere
  EXPECT_EQ(c[0], kInf);         // N: outside
  EXPECT_EQ(c[1], kInf);         // NE: outside
  EXPECT_DOUBLE_EQ(c[2], 4.0 + kS2);
  EXPECT_EQ(c[3], kInf);  // SE: into the wall
  EXPECT_DOUBLE_EQ(c[4], 6.0 + kS2);
  EXPECT_EQ(c[5], kInf);                             // SW: outside
  EXPECT_EQ(optimalMoves(g, ctg, {0, 3}), 1u << 2);  // E only
  // (2, 3): S to (2, 2) and SE to (3, 2) tie at 2 + sqrt 2; E to (3, 3) costs 4.
  moveCosts(g, ctg, {2, 3}, c);
  EXPECT_DOUBLE_EQ(c[2], 4.0);
  EXPECT_DOUBLE_EQ(c[3], 2.0 + kS2);  // SE
  EXPECT_DOUBLE_EQ(c[4], 2.0 + kS2);  // S
  EXPECT_EQ(c[5], kInf);              // SW: into the wall
  EXPECT_EQ(optimalMoves(g, ctg, {2, 3}), (1u << 3) | (1u << 4));
  // Next to the goal: the move onto it costs its step, and it is the only optimal one.
  EXPECT_EQ(optimalMoves(g, ctg, {2, 0}), 1u << 2);
  EXPECT_EQ(optimalMoves(g, ctg, {3, 0}), 0u);  // the goal itself
  EXPECT_EQ(optimalMoves(g, ctg, {1, 1}), 0u);  // a wall
}

TEST(ExactCost, RegretsOfTheLabelAreEachMovesExtraCostCapped) {
  // The same hand map, identity frame: regret = step + cost-to-go after the move - cost-to-go here.
  const maps::OccupancyGrid g = wallMap();
  OptimalMoveLabels labels;
  labels.reset(g, {3, 0});
  const MoveLabel corner = labels.at({0, 3}, 0);  // E optimal, S 2 cells longer, the rest collide
  EXPECT_EQ(corner.optimal, 1u << 2);
  EXPECT_FLOAT_EQ(corner.regret[2], 0.0f);
  EXPECT_FLOAT_EQ(corner.regret[4], 2.0f);  // (6 + sqrt 2) - (4 + sqrt 2)
  for (int a : {0, 1, 3, 5, 6, 7}) EXPECT_FLOAT_EQ(corner.regret[a], float(kRegretCap)) << "action " << a;
  const MoveLabel top = labels.at({2, 3}, 0);  // SE and S tie; E costs 4 against 2 + sqrt 2
  EXPECT_FLOAT_EQ(top.regret[3], 0.0f);
  EXPECT_FLOAT_EQ(top.regret[4], 0.0f);
  EXPECT_FLOAT_EQ(top.regret[2], float(4.0 - (2.0 + kS2)));
  EXPECT_FLOAT_EQ(top.regret[6], float(3.0 + kS2 + 1.0 - (2.0 + kS2)));  // W to (1, 3)
  const MoveLabel goal = labels.at({3, 0}, 0);
  EXPECT_EQ(goal.optimal, 0u);
  for (float r : goal.regret) EXPECT_EQ(r, 0.0f);
}

TEST(ExactCost, AVisitPenaltyRaisesTheRegretOfMovesIntoVisitedCells) {
  // At (2, 3) SE and S tie (regret 0), E costs 4 - (2 + sqrt 2). With (2, 2), S's target, visited twice and a
  // penalty of 0.5 a visit, S's regret becomes 1 and SE alone is optimal; the rest shift by nothing (SE stays
  // the best at 0). Penalty 0 gives the plain label.
  const maps::OccupancyGrid g = wallMap();
  OptimalMoveLabels labels;
  labels.reset(g, {3, 0});
  std::vector<std::uint16_t> visits(static_cast<std::size_t>(g.width() * g.height()), 0);
  visits[g.index(2, 2)] = 2;
  const MoveLabel plain = labels.at({2, 3}, 0), charged = labels.at({2, 3}, 0, visits, 0.5);
  EXPECT_EQ(plain.optimal, (1u << 3) | (1u << 4));
  EXPECT_EQ(charged.optimal, 1u << 3);
  EXPECT_FLOAT_EQ(charged.regret[3], 0.0f);
  EXPECT_FLOAT_EQ(charged.regret[4], 1.0f);
  EXPECT_FLOAT_EQ(charged.regret[2], plain.regret[2]);
  const MoveLabel none = labels.at({2, 3}, 0, visits, 0.0);
  EXPECT_EQ(none.optimal, plain.optimal);
  for (int a = 0; a < kActions; ++a) EXPECT_EQ(none.regret[a], plain.regret[a]);
  // The best penalised move is the new 0. From (2, 0) next to the goal: E (onto the goal, regret 0) visited
  // 4 times costs 2; N to (2, 1) and NE to (3, 1) cost sqrt 2 more than E unpenalised, unvisited: they lead.
  visits.assign(visits.size(), 0);
  visits[g.index(3, 0)] = 4;
  const MoveLabel near = labels.at({2, 0}, 0, visits, 0.5);
  EXPECT_EQ(near.optimal, (1u << 0) | (1u << 1));
  EXPECT_FLOAT_EQ(near.regret[1], 0.0f);
  EXPECT_FLOAT_EQ(near.regret[0], 0.0f);
  EXPECT_FLOAT_EQ(near.regret[2], float(2.0 - kS2));
}

TEST(ExactCost, LabelsEqualDijkstrasOptimalLengthsOnRandomWorlds) {
  maps::Rng rng(11);
  maps::GridSearch search;
  std::vector<double> ctg;
  for (int k = 0; k < 20; ++k) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
    search.costToGo(w.grid, w.goal, ctg);
    for (int y = 0; y < w.grid.height(); ++y)
      for (int x = 0; x < w.grid.width(); ++x) {
        const maps::SearchResult d = maps::dijkstra(w.grid, {x, y}, w.goal);
        const double label = ctg[w.grid.index(x, y)];
        if (!d.solved()) {
          EXPECT_EQ(label, kInf) << x << "," << y;
          continue;
        }
        EXPECT_NEAR(label, d.length, 1e-12) << x << "," << y;
        if (maps::Cell{x, y} == w.goal) continue;
        // The first move of Dijkstra's path is optimal, and the best move cost is the cost-to-go.
        double c[kActions];
        moveCosts(w.grid, ctg, {x, y}, c);
        const maps::Cell n = d.path[1];
        int first = -1;
        for (int a = 0; a < kActions; ++a)
          if (x + maps::kMoveDx[a] == n.x && y + maps::kMoveDy[a] == n.y) first = a;
        ASSERT_GE(first, 0);
        EXPECT_TRUE(optimalMoves(w.grid, ctg, {x, y}) & (1u << first)) << x << "," << y;
        EXPECT_NEAR(*std::min_element(c, c + kActions), label, 1e-12);
      }
  }
}

namespace {
// 21 x 11, a wall at x = 12 from y = 0 to 9: the way from the west half to the east half passes (12, 10).
maps::OccupancyGrid wallBeyondTheWindow() {
  maps::OccupancyGrid g(21, 11);
  for (int y = 0; y <= 9; ++y) g.set(12, y, maps::CellState::Occupied);
  return g;
}
}  // namespace

TEST(ExactCost, ALabelHorizonAssumesFreeSpaceBeyondIt) {
  // From (2, 5) to the goal (18, 5) the whole map's labels go round the wall's top: E and NE both start an
  // optimal path to (11, 10) (then straight through (12, 10), no corner cut, and diagonally down). Seen 4
  // cells around (2, 5) the wall is out of sight: E heads straight for the goal, 1 + 3 in the window + 12
  // beyond = 16, and NE costs sqrt 2 + (14 + sqrt 2), a regret of 2 sqrt 2 - 2, as SE's.
  const maps::OccupancyGrid g = wallBeyondTheWindow();
  OptimalMoveLabels whole, near;
  whole.reset(g, {18, 5});
  near.setHorizon(4);
  near.reset(g, {18, 5});
  const MoveLabel w = whole.at({2, 5}, 0), n = near.at({2, 5}, 0);
  EXPECT_EQ(w.optimal, (1u << 1) | (1u << 2));
  EXPECT_EQ(n.optimal, 1u << 2);
  EXPECT_NEAR(n.regret[2], 0.0, 1e-5);
  EXPECT_NEAR(n.regret[1], 2 * kS2 - 2, 1e-5);
  EXPECT_NEAR(n.regret[3], 2 * kS2 - 2, 1e-5);
  EXPECT_NEAR(n.regret[0], kS2, 1e-5);  // N: 1 + (15 + sqrt 2)
  // At (11, 5) the wall fills the window's height (y 1 to 9): free space is assumed beyond both its ends,
  // (11, 9) and (11, 1) tie at 4 + (3 + 4 sqrt 2), so N and S are optimal; the whole map knows the way is
  // north.
  EXPECT_EQ(whole.at({11, 5}, 0).optimal, 1u << 0);
  EXPECT_EQ(near.at({11, 5}, 0).optimal, (1u << 0) | (1u << 4));
  EXPECT_THROW(near.setHorizon(33), std::invalid_argument);
  EXPECT_THROW(near.setHorizon(-1), std::invalid_argument);
}

TEST(ExactCost, WithAHorizonTheVisitPenaltyIsChargedAlongTheWindowsPaths) {
  // Open 30 x 9, goal (20, 4), from (4, 4). Unvisited, E alone is optimal. With (6, 4), two cells ahead,
  // visited 4 times at 0.5 a visit, the window's paths step round it: E then NE over (6, 5), or NE or SE
  // first, each 14 + 2 sqrt 2 to the goal, so NE, E and SE tie. The whole map's labels charge only the move's
  // own target cell, (5, 4) unvisited: E stays alone.
  const maps::OccupancyGrid g(30, 9);
  std::vector<std::uint16_t> visits(g.size(), 0);
  visits[g.index(6, 4)] = 4;
  OptimalMoveLabels whole, near;
  near.setHorizon(4);
  whole.reset(g, {20, 4});
  near.reset(g, {20, 4});
  EXPECT_EQ(near.at({4, 4}, 0).optimal, 1u << 2);
  const MoveLabel charged = near.at({4, 4}, 0, visits, 0.5);
  EXPECT_EQ(charged.optimal, (1u << 1) | (1u << 2) | (1u << 3));
  EXPECT_NEAR(charged.regret[0], (16 + kS2) - (14 + 2 * kS2), 1e-5);  // N: 1 + octile((4, 5), goal)
  EXPECT_EQ(whole.at({4, 4}, 0, visits, 0.5).optimal, 1u << 2);
}

TEST(ExactCost, AHorizonThatCoversTheMapGivesTheWholeMapsLabels) {
  // Radius 20 from any cell of a 20 x 20 world sees all of it: the window's search is the whole map's
  // Dijkstra (its scores are floats: regrets within 1e-4).
  maps::Rng rng(31);
  int labelled = 0;
  for (int k = 0; k < 20; ++k) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
    OptimalMoveLabels whole, near;
    near.setHorizon(20);
    whole.reset(w.grid, w.goal);
    near.reset(w.grid, w.goal);
    for (int y = 0; y < w.grid.height(); ++y)
      for (int x = 0; x < w.grid.width(); ++x) {
        const MoveLabel a = whole.at({x, y}, 0), b = near.at({x, y}, 0);
        ASSERT_EQ(a.optimal, b.optimal) << "world " << k << " cell " << x << "," << y;
        for (int m = 0; m < kActions; ++m) ASSERT_NEAR(a.regret[m], b.regret[m], 1e-4);
        labelled += a.optimal != 0;
      }
  }
  EXPECT_GT(labelled, 20 * 200);
}
