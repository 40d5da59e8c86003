#include "ompl_dqn/learning/Rollout.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double euclid(maps::Cell a, maps::Cell b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }

std::int64_t squaredDistance(maps::Cell a, maps::Cell b) {
  const std::int64_t dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

// The actions in descending score order, one at a time (a step mostly asks for one or two, so no sort).
// Ties: lower action first, of the frame tieFrame gives if one is set; the frame is asked only when a
// comparison meets equal scores (whether the best remaining moves tie), which orders them as a full sort
// that asks it on any tie would.
class MoveOrder {
 public:
  MoveOrder(const float scores[kActions], const RolloutOptions& options, const maps::OccupancyGrid& grid,
            maps::Cell agent, maps::Cell goal, const std::vector<std::uint16_t>& visits)
      : scores_(scores), options_(options), grid_(grid), agent_(agent), goal_(goal), visits_(visits) {
    for (int a = 0; a < kActions; ++a) rank_[a] = a;
  }

  // The best action not returned yet (kActions calls at most).
  int next() {
    int best = -1;
    for (int a = 0; a < kActions; ++a) {
      if (taken_ & (1u << a)) continue;
      if (best < 0 || before(a, best)) best = a;
    }
    taken_ |= 1u << best;
    return best;
  }

 private:
  bool before(int a, int b) {
    if (scores_[a] != scores_[b]) return scores_[a] > scores_[b];
    if (!framed_ && options_.tieFrame) {
      const int s = options_.tieFrame(grid_, agent_, goal_, visits_);
      for (int c = 0; c < kActions; ++c) rank_[c] = applySymmetryToAction(s, c);
    }
    framed_ = true;
    return rank_[a] < rank_[b];
  }

  const float* scores_;
  const RolloutOptions& options_;
  const maps::OccupancyGrid& grid_;
  maps::Cell agent_, goal_;
  const std::vector<std::uint16_t>& visits_;
  int rank_[kActions];
  unsigned taken_{0};
  bool framed_{false};
};

maps::Cell moved(maps::Cell c, int a) { return {c.x + maps::kMoveDx[a], c.y + maps::kMoveDy[a]}; }

// Weighted A* from the start, f = g + w h (octile h), equal f broken by the policy: the rank of the move
// that reached the node in its parent's scores (0: the scorer's first choice), then the earlier push.
// Closed cells are not reopened; with the consistent octile h the path is at most w times optimal.
// A parent's ranks are asked of the scorer only when the heap compares two entries of equal f, one of them
// its child (a few percent of the expansions), so the order is the one every expansion's scores would give.
// \p noVisits: all zero. \p g, \p parent, \p closed: the grid's size, +infinity, -1 and 0; the cells whose g
// the search sets are appended to \p touched, for the caller to reset.
bool fallbackSearch(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                    const ActionScorer& score, const RolloutOptions& options,
                    const std::function<bool()>& stop, const std::vector<std::uint16_t>& noVisits,
                    std::vector<double>& g, std::vector<std::int64_t>& parent,
                    std::vector<std::uint8_t>& closed, std::vector<std::size_t>& touched, RolloutResult& r) {
  struct Entry {
    double f;
    std::uint64_t order;
    std::size_t index;
    std::size_t from;  // the parent's expansion, kStart for the start
    int move;          // the move from the parent
  };
  // Per expansion: its cell, and the rank of each move in its scores (-1 in [0] until they are asked).
  std::vector<std::size_t> expanded;
  std::vector<std::array<std::int8_t, kActions>> ranks;
  constexpr std::size_t kStart = std::numeric_limits<std::size_t>::max();
  float scores[kActions];
  const auto rankOf = [&](const Entry& e) {
    if (e.from == kStart) return 0;
    std::array<std::int8_t, kActions>& rank = ranks[e.from];
    if (rank[0] < 0) {
      const maps::Cell c = grid.cellOf(expanded[e.from]);
      score(grid, c, goal, noVisits, scores);
      ++r.scoredExpansions;
      MoveOrder order(scores, options, grid, c, goal, noVisits);
      for (int k = 0; k < kActions; ++k)
        rank[static_cast<std::size_t>(order.next())] = static_cast<std::int8_t>(k);
    }
    return static_cast<int>(rank[static_cast<std::size_t>(e.move)]);
  };
  const auto later = [&](const Entry& a, const Entry& b) {
    if (a.f != b.f) return a.f > b.f;
    const int ra = rankOf(a), rb = rankOf(b);
    if (ra != rb) return ra > rb;
    return a.order > b.order;
  };
  const double w = options.fallbackWeight;
  std::vector<Entry> open;
  std::uint64_t pushes = 0;
  const std::size_t s = grid.index(start.x, start.y), t = grid.index(goal.x, goal.y);
  touched.push_back(s);  // first: a throwing push leaves nothing set that the reset would miss
  g[s] = 0.0;
  open.push_back({w * maps::octileDistance(start, goal), pushes++, s, kStart, 0});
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
    if (options.beforeExpanding) options.beforeExpanding(c);
    const std::size_t from = expanded.size();
    expanded.push_back(e.index);
    ranks.push_back({-1});
    for (int a = 0; a < kActions; ++a) {
      if (!maps::moveAllowed(grid, c, maps::kMoveDx[a], maps::kMoveDy[a])) continue;
      const maps::Cell n = moved(c, a);
      const std::size_t ni = grid.index(n.x, n.y);
      const double ng = g[e.index] + ((a & 1) ? maps::kSqrt2 : 1.0);
      if (closed[ni] || ng >= g[ni]) continue;
      if (g[ni] == kInf) touched.push_back(ni);
      g[ni] = ng;
      parent[ni] = static_cast<std::int64_t>(e.index);
      open.push_back({ng + w * maps::octileDistance(n, goal), pushes++, ni, from, a});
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

void RolloutWorkspace::reserve(std::size_t cells, bool fallback) {
  if (visits_.size() < cells) visits_.resize(cells, 0);
  if (fallback) reserveSearch(cells);
}

void RolloutWorkspace::reserveSearch(std::size_t cells) {
  if (g_.size() < cells) g_.resize(cells, kInf);
  if (parent_.size() < cells) parent_.resize(cells, -1);
  if (closed_.size() < cells) closed_.resize(cells, 0);
}

void RolloutWorkspace::clearVisits() {
  for (const std::size_t i : visited_) visits_[i] = 0;
  visited_.clear();
}

void RolloutWorkspace::clearSearch() {
  for (const std::size_t i : touched_) {
    g_[i] = kInf;
    parent_[i] = -1;
    closed_[i] = 0;
  }
  touched_.clear();
}

RolloutResult rollout(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                      const ActionScorer& score, const RolloutOptions& options,
                      const std::function<bool()>& stop) {
  RolloutWorkspace workspace;
  return rollout(grid, start, goal, score, options, stop, workspace);
}

RolloutResult rollout(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal,
                      const ActionScorer& score, const RolloutOptions& options,
                      const std::function<bool()>& stop, RolloutWorkspace& workspace) {
  RolloutResult r;
  r.path.push_back(start);
  r.closest = start;
  if (start == goal) {
    r.reached = true;
    return r;
  }
  const int maxSteps = options.maxSteps > 0 ? options.maxSteps : 4 * (grid.width() + grid.height());
  // The scorers read visits.size() as the grid's: a workspace sized for a larger grid lends a vector of
  // this grid's size (the cells beyond it are 0, so shrinking and growing again keeps the invariant).
  std::vector<std::uint16_t>& visits = workspace.visits_;
  visits.resize(grid.size(), 0);
  // Whatever ends the rollout (a return, the stop, a scorer that throws), the cells it visited go back to 0
  // and the fallback's cells to their unset state, so that the workspace is ready for the next rollout.
  struct Reset {
    RolloutWorkspace& w;
    ~Reset() {
      w.clearVisits();
      w.clearSearch();
    }
  } reset{workspace};
  std::vector<std::size_t>& visited = workspace.visited_;
  visited.push_back(grid.index(start.x, start.y));
  visits[grid.index(start.x, start.y)] = 1;
  maps::Cell agent = start;
  float scores[kActions];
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
    MoveOrder order(scores, options, grid, agent, goal, visits);
    int chosen = -1, firstValid = -1, best = -1;
    for (int k = 0; k < kActions; ++k) {
      const int a = order.next();
      if (k == 0) best = a;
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
    if (options.maskInvalid && chosen != best) {
      const bool bestValid = maps::moveAllowed(grid, agent, maps::kMoveDx[best], maps::kMoveDy[best]);
      if (!bestValid) ++r.maskedMoves;
    }
    ++r.steps;
    if (!maps::moveAllowed(grid, agent, maps::kMoveDx[chosen], maps::kMoveDy[chosen])) {
      r.collided = true;
      break;
    }
    agent = moved(agent, chosen);
    length += (chosen & 1) ? maps::kSqrt2 : 1.0;
    const std::size_t i = grid.index(agent.x, agent.y);
    std::uint16_t& v = visits[i];
    if (v > 0) ++r.revisits;
    if (v == 0) visited.push_back(i);
    if (v < 65535) ++v;
    r.path.push_back(agent);
    if (squaredDistance(agent, goal) < squaredDistance(r.closest, goal)) r.closest = agent;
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
    workspace.clearVisits();  // the fallback sees no visits
    workspace.reserveSearch(grid.size());
    if (fallbackSearch(grid, start, goal, score, options, stop, visits, workspace.g_, workspace.parent_,
                       workspace.closed_, workspace.touched_, r)) {
      r.reached = true;
      r.closest = goal;
    } else {
      r.path = std::move(greedyPath);
    }
  }
  return r;
}

}  // namespace ompl_dqn::learning
