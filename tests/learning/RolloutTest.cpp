#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "../HandGrid.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/learning/WindowSearch.h"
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

// The length of a path whose every move is allowed on the grid (a failed test otherwise).
double validLength(const maps::OccupancyGrid& g, const std::vector<maps::Cell>& path) {
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const int dx = path[k].x - path[k - 1].x, dy = path[k].y - path[k - 1].y;
    EXPECT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && maps::moveAllowed(g, path[k - 1], dx, dy)) << k;
    length += dx != 0 && dy != 0 ? maps::kSqrt2 : 1.0;
  }
  return length;
}

// 32 x 32 random worlds at 20 % obstacles.
maps::RandomWorldOptions randomObstacles32() {
  maps::RandomWorldOptions wo;
  wo.width = wo.height = 32;
  wo.obstacles = 205;
  return wo;
}

// Two distinct free cells drawn uniformly.
std::pair<maps::Cell, maps::Cell> freePair(const maps::OccupancyGrid& grid, maps::Rng& rng) {
  maps::Cell a{0, 0}, b{0, 0};
  do {
    a = grid.cellOf(maps::uniformBelow(rng, grid.size()));
    b = grid.cellOf(maps::uniformBelow(rng, grid.size()));
  } while (!grid.isFree(a) || !grid.isFree(b) || a == b);
  return {a, b};
}

// The rollout's choice as first written, kept as the reference of its move order: all 8 moves stable-sorted
// by score, re-sorted in the frame's action order when any two scores tie, then the first the safeguards
// accept. \p masked: whether the best move was masked.
int referenceChoice(const float scores[kActions], const RolloutOptions& options,
                    const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                    const std::vector<std::uint16_t>& visits, bool& masked) {
  int order[kActions];
  std::iota(order, order + kActions, 0);
  std::stable_sort(order, order + kActions, [&](int a, int b) { return scores[a] > scores[b]; });
  bool tie = false;
  for (int k = 1; k < kActions; ++k) tie = tie || scores[order[k]] == scores[order[k - 1]];
  if (tie && options.tieFrame) {
    const int s = options.tieFrame(grid, agent, goal, visits);
    std::sort(order, order + kActions, [&](int a, int b) {
      if (scores[a] != scores[b]) return scores[a] > scores[b];
      return applySymmetryToAction(s, a) < applySymmetryToAction(s, b);
    });
  }
  int chosen = -1, firstValid = -1;
  for (int a : order) {
    const bool valid = maps::moveAllowed(grid, agent, maps::kMoveDx[a], maps::kMoveDy[a]);
    if (!valid && options.maskInvalid) continue;
    if (firstValid < 0) firstValid = a;
    if (!options.avoidRevisits) break;
    if (valid && visits[grid.index(agent.x + maps::kMoveDx[a], agent.y + maps::kMoveDy[a])] == 0) {
      chosen = a;
      break;
    }
    if (!valid) break;
  }
  if (chosen < 0) chosen = firstValid;
  masked = options.maskInvalid && chosen >= 0 && chosen != order[0] &&
           !maps::moveAllowed(grid, agent, maps::kMoveDx[order[0]], maps::kMoveDy[order[0]]);
  return chosen;
}

}  // namespace

TEST(Rollout, EveryStepTakesTheMoveOfAFullSortOfTheScores) {
  // Scores of three levels (and -infinity), so that ties are everywhere; every combination of the
  // safeguards, with and without a tie frame; the move of each step must be the reference's.
  maps::Rng rng(21);
  maps::RandomWorldOptions wo;
  wo.width = wo.height = 9;
  wo.obstacles = 16;
  int steps = 0, masked = 0, framed = 0;
  for (int i = 0; i < 400; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(wo, rng);
    const auto [start, goal] = freePair(w.grid, rng);
    RolloutOptions options;
    options.maskInvalid = i & 1;
    options.avoidRevisits = i & 2;
    options.maxSteps = 30;
    if (i & 4)
      options.tieFrame = [&](const maps::OccupancyGrid&, maps::Cell a, maps::Cell,
                             const std::vector<std::uint16_t>&) {
        ++framed;
        return (3 * a.x + 5 * a.y + i) % kSymmetries;
      };
    std::vector<int> expected;
    int expectedMasked = 0;
    const ActionScorer levels = [&](const maps::OccupancyGrid& g, maps::Cell agent, maps::Cell t,
                                    const std::vector<std::uint16_t>& visits, float scores[kActions]) {
      for (int a = 0; a < kActions; ++a) {
        const std::uint64_t level = maps::uniformBelow(rng, 4);
        scores[a] = level == 3 ? -std::numeric_limits<float>::infinity() : static_cast<float>(level);
      }
      bool m = false;
      expected.push_back(referenceChoice(scores, options, g, agent, t, visits, m));
      expectedMasked += m;
    };
    const RolloutResult r = rollout(w.grid, start, goal, levels, options);
    ASSERT_GE(expected.size(), r.path.size() - 1) << "world " << i;
    for (std::size_t k = 1; k < r.path.size(); ++k) {
      const int a = expected[k - 1];
      ASSERT_GE(a, 0) << "world " << i << " step " << k;
      EXPECT_EQ(r.path[k],
                (maps::Cell{r.path[k - 1].x + maps::kMoveDx[a], r.path[k - 1].y + maps::kMoveDy[a]}))
          << "world " << i << " step " << k;
    }
    EXPECT_EQ(r.maskedMoves, expectedMasked) << "world " << i;
    if (r.collided) {
      EXPECT_EQ(expected.size(), r.path.size()) << "world " << i;
    }
    steps += r.steps;
    masked += r.maskedMoves;
  }
  EXPECT_GT(steps, 2000);
  EXPECT_GT(masked, 200);
  EXPECT_GT(framed, 1000);
}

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
    EXPECT_EQ(r.path.front(), w.start);  // searched from the start, not appended to the failed rollout
    EXPECT_LE(validLength(w.grid, r.path),
              o.fallbackWeight * maps::dijkstra(w.grid, w.start, w.goal).length + 1e-9)
        << "world " << i;
  }
  EXPECT_GT(solvable, 800);
  EXPECT_GT(used, 100);
}

TEST(Rollout, FallbackWithWeightOneIsOptimal) {
  maps::Rng rng(9);
  maps::RandomWorldOptions wo = maps::complexWorld();
  wo.solvableOnly = true;
  RolloutOptions o;
  o.fallback = true;
  o.fallbackWeight = 1.0;
  o.maxSteps = 1;  // the fallback does all the work
  for (int i = 0; i < 200; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(wo, rng);
    const RolloutResult r = rollout(w.grid, w.start, w.goal, greedyDistanceScores, o);
    ASSERT_TRUE(r.reached) << "world " << i;
    EXPECT_NEAR(validLength(w.grid, r.path), maps::dijkstra(w.grid, w.start, w.goal).length, 1e-9)
        << "world " << i;
  }
}

TEST(Rollout, FallbackFollowsACorridorExactly) {
  // A serpentine corridor one cell wide: the only path, whatever the weight; greedy runs into its first wall.
  const maps::OccupancyGrid g = gridFrom({
      "S......",
      "######.",
      ".......",
      ".######",
      "......G",
  });
  RolloutOptions o;
  o.fallback = true;
  o.maxSteps = 3;
  const RolloutResult r = rollout(g, {0, 4}, {6, 0}, greedyDistanceScores, o);
  ASSERT_TRUE(r.reached);
  EXPECT_TRUE(r.fallbackUsed);
  EXPECT_EQ(r.path, maps::dijkstra(g, {0, 4}, {6, 0}).path);
  EXPECT_NEAR(validLength(g, r.path), 22.0, 1e-9);  // 6 + 2 + 6 + 2 + 6: every turn is a corner, no diagonal
  EXPECT_EQ(r.expansions, r.path.size());           // nothing off the path was expanded
}

TEST(Rollout, FallbackSolvesEveryConnectedPairOfARandomBatchWithinItsBound) {
  // 200 random 32 x 32 maps at 20 % obstacles, a random free pair each; the grid decides connectivity.
  maps::Rng rng(10);
  const maps::RandomWorldOptions wo = randomObstacles32();
  RolloutOptions o;
  o.fallback = true;
  o.maxSteps = 1;
  int connected = 0;
  for (int i = 0; i < 200; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(wo, rng);
    const auto [a, b] = freePair(w.grid, rng);
    const maps::SearchResult truth = maps::dijkstra(w.grid, a, b);
    const RolloutResult r = rollout(w.grid, a, b, greedyDistanceScores, o);
    ASSERT_EQ(r.reached, truth.solved()) << "world " << i;
    if (!truth.solved()) continue;
    ++connected;
    EXPECT_LE(validLength(w.grid, r.path), o.fallbackWeight * truth.length + 1e-9) << "world " << i;
  }
  EXPECT_GT(connected, 150);
}

// The fallback as first written, kept as the reference of the lazy one: weighted A* that asks the scorer at
// every expansion and pushes the children in its move order (equal scores in \p frame's action order when
// one is given), each entry ranked by its move's place in it. Returns the path (empty when none) and counts
// the expansions.
std::vector<maps::Cell> referenceFallback(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                                          const ActionScorer& score, const FrameFn& frame, double w,
                                          std::size_t& expansions) {
  struct Entry {
    double f;
    int rank;
    std::uint64_t order;
    std::size_t index;
  };
  const auto later = [](const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f > b.f;
    if (a.rank != b.rank) return a.rank > b.rank;
    return a.order > b.order;
  };
  std::vector<double> g(grid.size(), std::numeric_limits<double>::infinity());
  std::vector<std::int64_t> parent(grid.size(), -1);
  std::vector<std::uint8_t> closed(grid.size(), 0);
  const std::vector<std::uint16_t> noVisits(grid.size(), 0);
  std::vector<Entry> open;
  std::uint64_t pushes = 0;
  const std::size_t s = grid.index(start.x, start.y), t = grid.index(goal.x, goal.y);
  g[s] = 0.0;
  open.push_back({w * maps::octileDistance(start, goal), 0, pushes++, s});
  float scores[kActions];
  expansions = 0;
  while (!open.empty()) {
    std::pop_heap(open.begin(), open.end(), later);
    const Entry e = open.back();
    open.pop_back();
    if (closed[e.index]) continue;
    closed[e.index] = 1;
    ++expansions;
    if (e.index == t) break;
    const maps::Cell c = grid.cellOf(e.index);
    score(grid, c, goal, noVisits, scores);
    const int symmetry = frame ? frame(grid, c, goal, noVisits) : 0;
    std::array<int, kActions> order;
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) {
      if (scores[a] != scores[b]) return scores[a] > scores[b];
      return applySymmetryToAction(symmetry, a) < applySymmetryToAction(symmetry, b);
    });
    for (int k = 0; k < kActions; ++k) {
      const int a = order[static_cast<std::size_t>(k)];
      if (!maps::moveAllowed(grid, c, maps::kMoveDx[a], maps::kMoveDy[a])) continue;
      const maps::Cell n{c.x + maps::kMoveDx[a], c.y + maps::kMoveDy[a]};
      const std::size_t ni = grid.index(n.x, n.y);
      const double ng = g[e.index] + ((a & 1) ? maps::kSqrt2 : 1.0);
      if (closed[ni] || ng >= g[ni]) continue;
      g[ni] = ng;
      parent[ni] = static_cast<std::int64_t>(e.index);
      open.push_back({ng + w * maps::octileDistance(n, goal), k, pushes++, ni});
      std::push_heap(open.begin(), open.end(), later);
    }
  }
  std::vector<maps::Cell> path;
  if (!closed[t]) return path;
  for (std::int64_t i = static_cast<std::int64_t>(t); i != -1; i = parent[static_cast<std::size_t>(i)])
    path.push_back(grid.cellOf(static_cast<std::size_t>(i)));
  std::reverse(path.begin(), path.end());
  return path;
}

TEST(Rollout, TheFallbackAsksForScoresOnlyWhereTheyOrderATieAndSearchesAsIfAskedEverywhere) {
  // 400 random 32 x 32 maps at 20 % obstacles and 200 of 48 x 48 at 35 %, a random free pair each, the
  // window control as the scorer (its ties between moves are frequent), every other one with a tie frame
  // that varies from cell to cell: the same path and expansions as the reference that scores every
  // expansion, with the scorer asked for a small share of them.
  maps::Rng rng(14);
  WindowSearchScorer window(4, 0.5);
  const ActionScorer score = [&](const maps::OccupancyGrid& g, maps::Cell a, maps::Cell b,
                                 const std::vector<std::uint16_t>& v,
                                 float s[kActions]) { window(g, a, b, v, s); };
  RolloutOptions plain;
  plain.fallback = true;
  plain.maxSteps = 1;
  plain.detourLimit = 0.0;
  RolloutOptions framed = plain;
  framed.tieFrame = [](const maps::OccupancyGrid&, maps::Cell a, maps::Cell,
                       const std::vector<std::uint16_t>&) { return (3 * a.x + a.y) % kSymmetries; };
  std::size_t expanded = 0, scored = 0;
  int searched = 0;
  for (int i = 0; i < 600; ++i) {
    const RolloutOptions& o = i % 2 ? framed : plain;
    maps::RandomWorldOptions wo = randomObstacles32();
    if (i >= 400) {
      wo.width = wo.height = 48;
      wo.obstacles = 48 * 48 * 35 / 100;
    }
    const maps::RandomWorld w = maps::generateRandomWorld(wo, rng);
    const auto [a, b] = freePair(w.grid, rng);
    const RolloutResult r = rollout(w.grid, a, b, score, o);
    if (!r.fallbackUsed) continue;
    ++searched;
    std::size_t referenceExpansions = 0;
    const std::vector<maps::Cell> reference =
        referenceFallback(w.grid, a, b, score, o.tieFrame, o.fallbackWeight, referenceExpansions);
    EXPECT_EQ(r.reached, !reference.empty()) << "world " << i;
    if (r.reached) {
      EXPECT_EQ(r.path, reference) << "world " << i;
    }
    EXPECT_EQ(r.expansions, referenceExpansions) << "world " << i;
    EXPECT_LE(r.scoredExpansions, r.expansions) << "world " << i;
    expanded += r.expansions;
    scored += r.scoredExpansions;
  }
  EXPECT_GT(searched, 500);
  EXPECT_GT(scored, 0u);            // ties do occur, and the scores order them
  EXPECT_LT(scored * 4, expanded);  // but at a small share of the expansions
}

TEST(Rollout, TheDetourLimitBoundsEveryPathOfTheCompleteMode) {
  // GridGreedy with the planner's safeguards wanders on 32 x 32 maps at 20 % obstacles. With the detour
  // limit (1.5, the default) the complete mode's every path is at most 1.5 x optimal, the rollout's or the
  // fallback's; without it some reached rollouts are longer.
  maps::Rng rng(12);
  const maps::RandomWorldOptions wo = randomObstacles32();
  RolloutOptions limited;
  limited.fallback = true;
  RolloutOptions unlimited = limited;
  unlimited.detourLimit = 0.0;
  int longer = 0, stoppedByLimit = 0;
  for (int i = 0; i < 300; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(wo, rng);
    const auto [a, b] = freePair(w.grid, rng);
    const maps::SearchResult truth = maps::dijkstra(w.grid, a, b);
    if (!truth.solved()) continue;
    const RolloutResult r = rollout(w.grid, a, b, greedyDistanceScores, limited);
    ASSERT_TRUE(r.reached) << "world " << i;
    EXPECT_LE(validLength(w.grid, r.path), 1.5 * truth.length + 1e-9) << "world " << i;
    stoppedByLimit += r.detourStopped;
    const RolloutResult u = rollout(w.grid, a, b, greedyDistanceScores, unlimited);
    ASSERT_TRUE(u.reached);
    EXPECT_FALSE(u.detourStopped);
    longer += validLength(w.grid, u.path) > 1.5 * truth.length + 1e-9;
  }
  EXPECT_GT(stoppedByLimit, 5);
  EXPECT_GT(longer, 5);
}

TEST(Rollout, StopsWhenAsked) {
  maps::OccupancyGrid g(50, 50);
  const RolloutResult r = rollout(g, {0, 0}, {49, 49}, greedyDistanceScores, {}, [] { return true; });
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.steps, 0);
}

TEST(Rollout, AWorkspaceKeptFromRolloutToRolloutGivesWhatFreshBuffersGive) {
  // One workspace through rollouts on grids of three sizes (growing and shrinking), with the fallback, with a
  // rollout stopped halfway and one whose scorer throws between them: every result equals the rollout's with
  // buffers of its own. The scorer charges visited cells (GridWindow's penalty form), so a visit count left
  // over from an earlier rollout, or a fallback cell left set, would change the moves or the search.
  maps::Rng rng(21);
  RolloutWorkspace workspace;
  RolloutOptions o;
  o.fallback = true;
  WindowSearchScorer window(4, 0.5);
  const ActionScorer score = [&](const maps::OccupancyGrid& g, maps::Cell a, maps::Cell b,
                                 const std::vector<std::uint16_t>& visits, float s[kActions]) {
    EXPECT_EQ(visits.size(), g.size());
    window(g, a, b, visits, s);
  };
  int fallbacks = 0, compared = 0, thrown = 0;
  for (int i = 0; i < 60; ++i) {
    maps::RandomWorldOptions wo;
    wo.width = wo.height = std::array<int, 3>{32, 48, 20}[i % 3];
    wo.obstacles = wo.width * wo.height * 3 / 10;
    const maps::RandomWorld w = maps::generateRandomWorld(wo, rng);
    const auto [a, b] = freePair(w.grid, rng);
    // Two steps, then the fallback: stopped 3 expansions into the search, or its scorer throwing at the
    // fallback's first call, so that the rollout's visits and the fallback's cells are left behind for the
    // reset.
    RolloutOptions short2 = o;
    short2.maxSteps = 2;
    if (i % 10 == 4) {
      int polls = 0;
      const RolloutResult s = rollout(
          w.grid, a, b, score, short2, [&] { return ++polls > 5; }, workspace);
      if (!s.reached) {
        EXPECT_TRUE(s.stopped && s.fallbackUsed && s.expansions == 3) << "rollout " << i;
      }
      continue;
    }
    if (i % 10 == 7) {
      int calls = 0;
      const ActionScorer throwing = [&](const maps::OccupancyGrid& g, maps::Cell p, maps::Cell q,
                                        const std::vector<std::uint16_t>& v, float s[kActions]) {
        if (++calls > 2) throw std::runtime_error("scorer");
        score(g, p, q, v, s);
      };
      try {
        rollout(w.grid, a, b, throwing, short2, {}, workspace);
      } catch (const std::runtime_error&) {
        ++thrown;
      }
      continue;
    }
    const RolloutResult fresh = rollout(w.grid, a, b, score, o);
    const RolloutResult kept = rollout(w.grid, a, b, score, o, {}, workspace);
    ++compared;
    fallbacks += fresh.fallbackUsed;
    EXPECT_EQ(kept.path, fresh.path) << "rollout " << i;
    EXPECT_EQ(kept.reached, fresh.reached) << "rollout " << i;
    EXPECT_EQ(kept.steps, fresh.steps) << "rollout " << i;
    EXPECT_EQ(kept.revisits, fresh.revisits) << "rollout " << i;
    EXPECT_EQ(kept.fallbackUsed, fresh.fallbackUsed) << "rollout " << i;
    EXPECT_EQ(kept.expansions, fresh.expansions) << "rollout " << i;
    EXPECT_EQ(kept.closest, fresh.closest) << "rollout " << i;
  }
  EXPECT_EQ(compared, 48);
  EXPECT_GT(fallbacks, 5);  // the fallback's buffers were reused too
  EXPECT_GE(thrown, 4);     // of 6: those whose fallback asks for scores (where its queue meets a tie)
}
