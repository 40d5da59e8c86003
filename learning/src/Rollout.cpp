#include "ompl_dqn/learning/Rollout.h"

#include <algorithm>
#include <array>
#include <cmath>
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

// Depth-first search in score order from the start: complete on the grid (each cell entered once).
bool fallbackSearch(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                    const ActionScorer& score, const std::function<bool()>& stop, RolloutResult& r) {
  std::vector<std::uint16_t> seen(grid.size(), 0);
  std::vector<maps::Cell> stack{start};
  std::vector<std::array<int, kActions>> orders;
  std::vector<int> next;
  const auto push = [&](maps::Cell c) {
    seen[grid.index(c.x, c.y)] = 1;
    float s[kActions];
    score(grid, c, goal, seen, s);
    std::array<int, kActions> o;
    ranked(s, o.data(), {}, grid, c, goal, seen);
    orders.push_back(o);
    next.push_back(0);
    ++r.expansions;
  };
  stack.clear();
  stack.push_back(start);
  push(start);
  while (!stack.empty()) {
    if (stop && stop()) {
      r.stopped = true;
      return false;
    }
    const maps::Cell c = stack.back();
    if (c == goal) {
      r.path = stack;
      return true;
    }
    bool advanced = false;
    while (next.back() < kActions) {
      const int a = orders.back()[next.back()++];
      if (!maps::moveAllowed(grid, c, maps::kMoveDx[a], maps::kMoveDy[a])) continue;
      const maps::Cell n = moved(c, a);
      if (seen[grid.index(n.x, n.y)]) continue;
      stack.push_back(n);
      push(n);
      advanced = true;
      break;
    }
    if (!advanced) {
      stack.pop_back();
      orders.pop_back();
      next.pop_back();
    }
  }
  return false;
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
    std::uint16_t& v = visits[grid.index(agent.x, agent.y)];
    if (v > 0) ++r.revisits;
    if (v < 65535) ++v;
    r.path.push_back(agent);
    if (euclid(agent, goal) < euclid(r.closest, goal)) r.closest = agent;
    if (agent == goal) {
      r.reached = true;
      return r;
    }
  }
  if (options.fallback && !r.stopped) {
    r.fallbackUsed = true;
    std::vector<maps::Cell> greedyPath = r.path;
    if (fallbackSearch(grid, start, goal, score, stop, r)) {
      r.reached = true;
      r.closest = goal;
    } else {
      r.path = std::move(greedyPath);
    }
  }
  return r;
}

}  // namespace ompl_dqn::learning
