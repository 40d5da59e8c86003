#include <gtest/gtest.h>

#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/Random.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn::maps;

namespace {
OccupancyGrid gridFrom(const std::vector<std::string>& rowsTopDown) {
  const int h = static_cast<int>(rowsTopDown.size()), w = static_cast<int>(rowsTopDown[0].size());
  OccupancyGrid g(w, h);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x)
      if (rowsTopDown[r][x] == '#') g.set(x, h - 1 - r, CellState::Occupied);
  return g;
}
}  // namespace

TEST(GridSearch, EmptyGridLengthsAreOctile) {
  OccupancyGrid g(5, 5);
  EXPECT_NEAR(dijkstra(g, {0, 0}, {4, 4}).length, 4 * kSqrt2, 1e-12);
  EXPECT_NEAR(dijkstra(g, {0, 0}, {4, 2}).length, 2 + 2 * kSqrt2, 1e-12);
  EXPECT_NEAR(dijkstra(g, {2, 2}, {2, 2}).length, 0.0, 1e-12);
  const SearchResult r = dijkstra(g, {0, 0}, {4, 0});
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.path.size(), 5u);
  EXPECT_EQ(r.path.front(), (Cell{0, 0}));
  EXPECT_EQ(r.path.back(), (Cell{4, 0}));
}

TEST(GridSearch, NoCornerCutting) {
  // One obstacle beside the diagonal: the diagonal move is forbidden, the detour costs 2, not sqrt(2).
  OccupancyGrid g(2, 2);
  g.set(1, 0, CellState::Occupied);
  EXPECT_NEAR(dijkstra(g, {0, 0}, {1, 1}).length, 2.0, 1e-12);
  // Two obstacles touching at a corner close the pinch completely.
  g.set(0, 1, CellState::Occupied);
  EXPECT_EQ(dijkstra(g, {0, 0}, {1, 1}).status, SearchStatus::NoPath);
  EXPECT_EQ(astar(g, {0, 0}, {1, 1}).status, SearchStatus::NoPath);
}

TEST(GridSearch, CentreObstacleForcesTheLongWayRound) {
  // 3 x 3 with the centre blocked: no diagonal move touches the centre's corner, so (0,0) -> (2,2) is 4.
  OccupancyGrid g(3, 3);
  g.set(1, 1, CellState::Occupied);
  EXPECT_NEAR(dijkstra(g, {0, 0}, {2, 2}).length, 4.0, 1e-12);
  // Without the corner rule it would be 2 + sqrt(2) (via (1,0) and (2,1)).
}

TEST(GridSearch, WallWithGap) {
  const OccupancyGrid g = gridFrom({
      "......",
      "####.#",
      "......",
  });
  // (0,2) top-left to (0,0) bottom-left through the gap at x = 4:
  // (0,2) -> (3,2) is 3, (3,2) -> (4,1) diagonal is blocked by (3,1), so (4,2) -> (4,1) -> (4,0) straight,
  // then back to (0,0): 4 + 1 + 1 + 4 = 10; (4,1) -> (3,0) diagonal is blocked by (3,1) too.
  EXPECT_NEAR(dijkstra(g, {0, 2}, {0, 0}).length, 10.0, 1e-12);
  EXPECT_NEAR(astar(g, {0, 2}, {0, 0}).length, 10.0, 1e-12);
}

TEST(GridSearch, InvalidEndpoints) {
  OccupancyGrid g(3, 3);
  g.set(0, 0, CellState::Occupied);
  g.set(2, 2, CellState::Unknown);
  EXPECT_EQ(dijkstra(g, {0, 0}, {1, 1}).status, SearchStatus::InvalidStart);
  EXPECT_EQ(dijkstra(g, {1, 1}, {2, 2}).status, SearchStatus::InvalidGoal);
  EXPECT_EQ(astar(g, {-1, 1}, {1, 1}).status, SearchStatus::InvalidStart);
  EXPECT_EQ(astar(g, {1, 1}, {3, 1}).status, SearchStatus::InvalidGoal);
}

TEST(GridSearch, AStarEqualsDijkstraOnAThousandRandomWorlds) {
  Rng rng(7);
  GridSearch search;
  int solvable = 0;
  for (int i = 0; i < 1000; ++i) {
    RandomWorldOptions o = i % 2 ? complexWorld() : simpleWorld();
    const RandomWorld w = generateRandomWorld(o, rng);
    const SearchResult d = search.dijkstra(w.grid, w.start, w.goal);
    const SearchResult a = search.astar(w.grid, w.start, w.goal);
    ASSERT_EQ(d.status, a.status) << "world " << i;
    if (!d.solved()) continue;
    ++solvable;
    ASSERT_NEAR(d.length, a.length, 1e-9) << "world " << i;
    EXPECT_LE(a.expansions, d.expansions);
    // The path is made of allowed moves and its length adds up.
    double len = 0.0;
    for (std::size_t k = 1; k < a.path.size(); ++k) {
      const int dx = a.path[k].x - a.path[k - 1].x, dy = a.path[k].y - a.path[k - 1].y;
      ASSERT_TRUE(moveAllowed(w.grid, a.path[k - 1], dx, dy));
      len += (dx != 0 && dy != 0) ? kSqrt2 : 1.0;
    }
    EXPECT_NEAR(len, a.length, 1e-9);
  }
  EXPECT_GT(solvable, 500);
}

TEST(GridSearch, DistancesFromMatchPointQueries) {
  Rng rng(3);
  const RandomWorld w = generateRandomWorld(complexWorld(), rng);
  GridSearch search;
  const std::vector<double> d = search.distancesFrom(w.grid, w.start);
  ASSERT_EQ(d.size(), w.grid.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    const SearchResult r = dijkstra(w.grid, w.start, w.grid.cellOf(i));
    if (r.solved())
      EXPECT_NEAR(d[i], r.length, 1e-9);
    else
      EXPECT_TRUE(std::isinf(d[i]));
  }
}

TEST(GridSearch, StopCallbackStops) {
  OccupancyGrid g(200, 200);
  GridSearch search;
  const SearchResult r = search.dijkstra(g, {0, 0}, {199, 199}, [] { return true; });
  EXPECT_EQ(r.status, SearchStatus::Stopped);
  EXPECT_EQ(r.expansions, 1024u);
}

TEST(GridSearch, ReusedOnTwoShapesOfOnePaddedSizeGivesEachItsOwnDistances) {
  // 20 x 30 and 30 x 20 pad to the same 22 x 32 cells; the second search must not walk through the first
  // layout's border (it did: stale free cells where the new border lies, the map set of mixed shapes
  // crashed).
  Rng rng(4);
  GridSearch reused;
  for (int k = 0; k < 20; ++k) {
    const bool wide = k % 2 == 0;
    OccupancyGrid g(wide ? 30 : 20, wide ? 20 : 30);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (uniform01(rng) < 0.2) g.set(g.cellOf(i), CellState::Occupied);
    const Cell goal{1, 1};
    g.set(goal, CellState::Free);
    std::vector<double> mine, fresh;
    reused.costToGo(g, goal, mine);
    GridSearch().costToGo(g, goal, fresh);
    ASSERT_EQ(mine, fresh) << "map " << k;
    const Cell far{g.width() - 2, g.height() - 2};
    if (!g.isFree(far)) continue;
    EXPECT_EQ(reused.dijkstra(g, goal, far).length, GridSearch().dijkstra(g, goal, far).length);
  }
}

namespace {
// Length in cells of a path, asserting that every move is allowed.
double checkedLength(const OccupancyGrid& g, const std::vector<Cell>& path) {
  double len = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int dx = path[k].x - path[k - 1].x, dy = path[k].y - path[k - 1].y;
    EXPECT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && moveAllowed(g, path[k - 1], dx, dy))
        << "move " << k;
    len += (dx != 0 && dy != 0) ? kSqrt2 : 1.0;
  }
  return len;
}
}  // namespace

TEST(GridSearch, ABandAroundADetourHoldsTheShortcutThatTheDetourPassedBy) {
  // The corridor goes east along the bottom row, up the east column and back west along the top row to
  // (0, 4): length 4 + 4 + 4 = 12. The straight way up the west column (4) is one cell beside the start.
  OccupancyGrid g(5, 5);
  std::vector<Cell> corridor;
  for (int x = 0; x <= 4; ++x) corridor.push_back({x, 0});
  for (int y = 1; y <= 4; ++y) corridor.push_back({4, y});
  for (int x = 3; x >= 0; --x) corridor.push_back({x, 4});
  GridSearch search;
  const SearchResult own = search.astarWithin(g, corridor, 0);
  ASSERT_TRUE(own.solved());
  EXPECT_DOUBLE_EQ(own.length, 12.0);  // band 0: the corridor's own cells, whose best path is itself
  const SearchResult one = search.astarWithin(g, corridor, 1);
  ASSERT_TRUE(one.solved());
  // Within one cell of the corridor: every cell but (0, 2), (1, 2) and (2, 2), so the west column is cut
  // and the way round passes x = 3. Expected: the optimum on the band taken as a map of its own (the rest
  // blocked, corner rule included).
  OccupancyGrid bandOnly(5, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 5; ++x) {
      bool near = false;  // (the corridor has no diagonal move: the band is the cells within one)
      for (const Cell& c : corridor) near = near || (std::abs(c.x - x) <= 1 && std::abs(c.y - y) <= 1);
      if (!near) bandOnly.set(x, y, CellState::Occupied);
    }
  EXPECT_DOUBLE_EQ(one.length, dijkstra(bandOnly, {0, 0}, {0, 4}).length);
  EXPECT_LT(one.length, 12.0);
  const SearchResult wide = search.astarWithin(g, corridor, 4);
  ASSERT_TRUE(wide.solved());
  EXPECT_DOUBLE_EQ(wide.length, 4.0);  // the band covers the map: the optimum
  EXPECT_DOUBLE_EQ(checkedLength(g, wide.path), 4.0);
  EXPECT_EQ(wide.path.front(), (Cell{0, 0}));
  EXPECT_EQ(wide.path.back(), (Cell{0, 4}));
  // The searches after it see the whole grid again.
  EXPECT_DOUBLE_EQ(search.astar(g, {0, 0}, {4, 4}).length, 4 * kSqrt2);
}

TEST(GridSearch, ABandSearchIsNeverLongerThanItsCorridorNorShorterThanTheOptimum) {
  // Corridors: the paths of weighted A* (weight 3), made of allowed moves, on 300 random worlds.
  Rng rng(11);
  GridSearch search, band;
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const RandomWorld w = generateRandomWorld(i % 2 ? complexWorld() : simpleWorld(), rng);
    const SearchResult detour = search.astar(w.grid, w.start, w.goal, 3.0);
    if (!detour.solved()) continue;
    ++checked;
    const double optimum = search.astar(w.grid, w.start, w.goal).length;
    for (int b : {0, 1, 2}) {
      const SearchResult s = band.astarWithin(w.grid, detour.path, b);
      ASSERT_TRUE(s.solved()) << "world " << i << " band " << b;
      EXPECT_LE(s.length, detour.length + 1e-9) << "world " << i << " band " << b;
      EXPECT_GE(s.length, optimum - 1e-9) << "world " << i << " band " << b;
      EXPECT_NEAR(checkedLength(w.grid, s.path), s.length, 1e-9);
      EXPECT_EQ(s.path.front(), w.start);
      EXPECT_EQ(s.path.back(), w.goal);
    }
    EXPECT_NEAR(band.astarWithin(w.grid, detour.path, 20).length, optimum, 1e-9) << "world " << i;
  }
  EXPECT_GT(checked, 150);
}

TEST(GridSearch, ABandSearchAfterAnyOtherSearchIsThatOfAFreshSearcher) {
  // One searcher reused in every order (a wide band, then a narrow one; A* filling its passability with
  // the whole grid, then a band) gives each band search the path of a searcher that ran nothing before.
  Rng rng(12);
  GridSearch reused;
  int checked = 0;
  for (int i = 0; i < 100; ++i) {
    const RandomWorld w = generateRandomWorld(i % 2 ? complexWorld() : simpleWorld(), rng);
    GridSearch fresh;
    const SearchResult detour = fresh.astar(w.grid, w.start, w.goal, 3.0);
    if (!detour.solved()) continue;
    ++checked;
    for (int b : {3, 0, 1, 0}) {
      if (b == 1) (void)reused.astar(w.grid, w.start, w.goal);
      const SearchResult s = reused.astarWithin(w.grid, detour.path, b);
      const SearchResult t = GridSearch().astarWithin(w.grid, detour.path, b);
      EXPECT_EQ(s.path, t.path) << "world " << i << " band " << b;
      EXPECT_EQ(s.expansions, t.expansions) << "world " << i << " band " << b;
    }
  }
  EXPECT_GT(checked, 50);
}

TEST(GridSearch, ABandSearchRefusesAnEmptyCorridorOrBlockedEnds) {
  OccupancyGrid g(4, 4);
  g.set(3, 3, CellState::Occupied);
  GridSearch search;
  EXPECT_EQ(search.astarWithin(g, {}, 1).status, SearchStatus::InvalidStart);
  EXPECT_EQ(search.astarWithin(g, {{0, 0}, {1, 1}}, -1).status, SearchStatus::InvalidStart);
  EXPECT_EQ(search.astarWithin(g, {{0, 0}, {3, 3}}, 1).status, SearchStatus::InvalidGoal);
}
