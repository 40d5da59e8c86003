#include "ompl_dqn/learning/Rollout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

namespace {

double euclid(maps::Cell a, maps::Cell b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

// Actions in descending score order; ties: lower action first, of the frame tieFrame gives if one is set.
void ranked(const float scores[kActions], int order[kActions], const RolloutOptions& options,
            const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
            const std::vector<std::uint16_t>& visits) {
  std::iota(order, order + kActions, 0);
  std::stable_sort(order, order + kActions, [&](int a, int b) { return scores[a] > scores[b]; });
  if (!options.tieFrame) return;
  bool tie = false;
  for (int k = 1; k < kActions && !tie; ++k) tie = scores[order[k]] == scores[order[k - 1]];
  if (!tie) return;
  const int s = options.tieFrame(grid, agent, goal, visits);
  std::sort(order, order + kActions, [&](int a, int b) {
    if (scores[a] != scores[b]) return scores[a] > scores[b];
    return applySymmetryToAction(s, a) < applySymmetryToAction(s, b);
  });
}

maps::Cell moved(maps::Cell c, int a) { return {c.x + maps::kMoveDx[a], c.y + maps::kMoveDy[a]}; }

// Weighted A* from the start, f = g + w h (octile h), equal f broken by the policy: the rank of the move
// that reached the node in its parent's scores (0: the scorer's first choice), then the earlier push.
// Closed cells are not reopened; with the consistent octile h the path is at most w times optimal.
bool fallbackSearch(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                    const ActionScorer& score, const RolloutOptions& options,
                    const std::function<bool()>& stop, RolloutResult& r) {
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
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double w = options.fallbackWeight;
  const std::vector<std::uint16_t> noVisits(grid.size(), 0);
  std::vector<double> g(grid.size(), kInf);
  std::vector<std::int64_t> parent(grid.size(), -1);
  std::vector<std::uint8_t> closed(grid.size(), 0);
  std::vector<Entry> open;
  std::uint64_t pushes = 0;
  const std::size_t s = grid.index(start.x, start.y), t = grid.index(goal.x, goal.y);
  g[s] = 0.0;
  open.push_back({w * maps::octileDistance(start, goal), 0, pushes++, s});
  float scores[kActions];
  int order[kActions];
  while (!open.empty()) {
    if (stop && stop()) {
      r.stopped = true;
      return false;
    }
    std::pop_heap(open.begin(), open.end(), later);
    const Entry e = open.back();
    open.pop_back();
    if (closed[e.index]) continue;
    closed[e.index] = 1;
    ++r.expansions;
    if (e.index == t) break;
    const maps::Cell c = grid.cellOf(e.index);
    score(grid, c, goal, noVisits, scores);
    ranked(scores, order, options, grid, c, goal, noVisits);
    for (int k = 0; k < kActions; ++k) {
      const int a = order[k];
      if (!maps::moveAllowed(grid, c, maps::kMoveDx[a], maps::kMoveDy[a])) continue;
      const maps::Cell n = moved(c, a);
      const std::size_t ni = grid.index(n.x, n.y);
      const double ng = g[e.index] + ((a & 1) ? maps::kSqrt2 : 1.0);
      if (closed[ni] || ng >= g[ni]) continue;
      g[ni] = ng;
      parent[ni] = static_cast<std::int64_t>(e.index);
      open.push_back({ng + w * maps::octileDistance(n, goal), k, pushes++, ni});
      std::push_heap(open.begin(), open.end(), later);
    }
  }
  if (!closed[t]) return false;
  r.path.clear();
  for (std::int64_t i = static_cast<std::int64_t>(t); i != -1; i = parent[static_cast<std::size_t>(i)])
    r.path.push_back(grid.cellOf(static_cast<std::size_t>(i)));
  std::reverse(r.path.begin(), r.path.end());
  return true;
}

}  // namespace

void greedyDistanceScores(const maps::OccupancyGrid&, maps::Cell agent, maps::Cell goal,
                          const std::vector<std::uint16_t>&, float scores[kActions]) {
  for (int a = 0; a < kActions; ++a) scores[a] = static_cast<float>(-euclid(moved(agent, a), goal));
}

RolloutResult rollout(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                      const ActionScorer& score, const RolloutOptions& options,
                      const std::function<bool()>& stop) {
  RolloutResult r;
  r.path.push_back(start);
  r.closest = start;
  if (start == goal) {
    r.reached = true;
    return r;
  }
  const int maxSteps = options.maxSteps > 0 ? options.maxSteps : 4 * (grid.width() + grid.height());
  std::vector<std::uint16_t> visits(grid.size(), 0);
  visits[grid.index(start.x, start.y)] = 1;
  maps::Cell agent = start;
  float scores[kActions];
  int order[kActions];
  const double budget = options.fallback && options.detourLimit > 0.0
                            ? options.detourLimit * maps::octileDistance(start, goal)
                            : std::numeric_limits<double>::infinity();
  double length = 0.0;
  while (r.steps < maxSteps) {
    if (stop && stop()) {
      r.stopped = true;
      break;
    }
    score(grid, agent, goal, visits, scores);
    ranked(scores, order, options, grid, agent, goal, visits);
    int chosen = -1, firstValid = -1;
    for (int k = 0; k < kActions; ++k) {
      const int a = order[k];
      const bool valid = maps::moveAllowed(grid, agent, maps::kMoveDx[a], maps::kMoveDy[a]);
      if (!valid && options.maskInvalid) continue;
      if (firstValid < 0) firstValid = a;
      if (!options.avoidRevisits) break;
      const maps::Cell n = moved(agent, a);
      if (valid && visits[grid.index(n.x, n.y)] == 0) {
        chosen = a;
        break;
      }
      if (!valid) break;  // unmasked: a collision that revisit avoidance cannot prefer over
    }
    if (chosen < 0) chosen = firstValid;
    if (chosen < 0) break;  // every move collides
    if (options.maskInvalid && chosen != order[0]) {
      const bool bestValid = maps::moveAllowed(grid, agent, maps::kMoveDx[order[0]], maps::kMoveDy[order[0]]);
      if (!bestValid) ++r.maskedMoves;
    }
    ++r.steps;
    if (!maps::moveAllowed(grid, agent, maps::kMoveDx[chosen], maps::kMoveDy[chosen])) {
      r.collided = true;
      break;
    }
    agent = moved(agent, chosen);
    length += (chosen & 1) ? maps::kSqrt2 : 1.0;
    std::uint16_t& v = visits[grid.index(agent.x, agent.y)];
    if (v > 0) ++r.revisits;
    if (v < 65535) ++v;
    r.path.push_back(agent);
    if (euclid(agent, goal) < euclid(r.closest, goal)) r.closest = agent;
    if (agent == goal) {
      r.reached = true;
      return r;
    }
    if (length + maps::octileDistance(agent, goal) > budget * (1.0 + 1e-12)) {
      r.detourStopped = true;
      break;
    }
  }
  if (options.fallback && !r.stopped) {
    r.fallbackUsed = true;
    std::vector<maps::Cell> greedyPath = r.path;
    if (fallbackSearch(grid, start, goal, score, options, stop, r)) {
      r.reached = true;
      r.closest = goal;
    } else {
      r.path = std::move(greedyPath);
    }
  }
  return r;
}

}  // namespace ompl_dqn::learning
