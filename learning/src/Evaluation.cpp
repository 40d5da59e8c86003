#include "ompl_dqn/learning/Evaluation.h"

#include <algorithm>
#include <limits>

#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/maps/MapFamilies.h"

namespace ompl_dqn::learning {

std::vector<maps::RandomWorld> evaluationWorlds(int count, std::uint64_t seed, int obstacles,
                                                const std::atomic<bool>* stop) {
  std::vector<maps::RandomWorld> worlds;
  maps::Rng rng(seed);
  for (int i = 0; i < count && !(stop && stop->load()); ++i) {
    maps::RandomWorldOptions o = i % 2 == 0 ? maps::complexWorld() : maps::simpleWorld();
    if (obstacles > 0) o.obstacles = obstacles;
    o.solvableOnly = true;
    worlds.push_back(maps::generateRandomWorld(o, rng));
  }
  return worlds;
}

std::vector<ValidationQuery> validationQueries(const MapMixture& mixture, int count, std::uint64_t seed,
                                               const std::atomic<bool>* stop) {
  std::vector<ValidationQuery> queries;
  maps::Rng rng(seed);
  for (int i = 0; i < count && !(stop && stop->load()); ++i) {
    MixtureMap m = mixture.draw(rng);
    const maps::Query q = maps::drawQuery(*m.grid, rng, 1.0);
    queries.push_back({std::move(m.grid), q.start, q.goal, std::move(m.family)});
  }
  return queries;
}

int greedyWorldAction(const DqnAgent& agent, const ObservationEncoder& encoder,
                      const maps::OccupancyGrid& grid, maps::Cell agentCell, maps::Cell goal,
                      const std::vector<std::uint16_t>& visits, float* observation) {
  const int frame = encoder.encode(grid, agentCell, goal, visits, observation);
  return worldAction(frame, agent.greedyAction(observation));
}

namespace {

// The last step of a greedy rollout from start to goal on grid.
StepResult greedyRollout(const Policy& policy, const maps::OccupancyGrid& grid, maps::Cell start,
                         maps::Cell goal, const MdpConfig& mdp) {
  GridMdp m(grid, start, goal, mdp);
  StepResult r;
  while (!m.done()) r = m.step(policy.greedyMove(m.grid(), m.agent(), m.goal(), m.visits()));
  return r;
}

// The greedy policy's outcome on one query: plain greedy in the MDP, or with \p safeguards the rollout
// DQNPlanner takes (no collision; a miss is a truncation).
struct GreedyJudge {
  GreedyJudge(const Policy& p, const MdpConfig& m, bool s) : policy(p), mdp(m), safeguards(s) {
    options = plannerSafeguards();
    options.tieFrame = policy.tieFrame();
    scorer = policy.scorer();
  }
  StepResult operator()(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal) {
    if (!safeguards) return greedyRollout(policy, grid, start, goal, mdp);
    StepResult r;
    r.reachedGoal = rollout(grid, start, goal, scorer, options, {}, workspace).reached;
    r.truncated = !r.reachedGoal;
    return r;
  }
  const Policy& policy;
  const MdpConfig& mdp;
  bool safeguards;
  RolloutOptions options;
  ActionScorer scorer;
  RolloutWorkspace workspace;
};

void tally(Evaluation& e, const StepResult& r) {
  e.success += r.reachedGoal;
  e.collision += r.collided;
  e.truncated += r.truncated;
}

void normalise(Evaluation& e, std::size_t n) {
  const double d = static_cast<double>(n);
  e.success /= d;
  e.collision /= d;
  e.truncated /= d;
}

}  // namespace

Evaluation evaluateGreedy(const DqnAgent& agent, const ObservationEncoder& encoder,
                          const std::vector<maps::RandomWorld>& worlds, const MdpConfig& mdp,
                          bool safeguards) {
  Evaluation e;
  if (worlds.empty()) return e;
  const Policy policy(agent.online(), encoder.config());
  GreedyJudge judge(policy, mdp, safeguards);
  for (const maps::RandomWorld& w : worlds) tally(e, judge(w.grid, w.start, w.goal));
  normalise(e, worlds.size());
  return e;
}

Evaluation evaluateGreedy(const DqnAgent& agent, const ObservationEncoder& encoder,
                          const std::vector<ValidationQuery>& queries,
                          const std::vector<std::string>& families, const MdpConfig& mdp, bool safeguards) {
  Evaluation e;
  std::vector<double> reached(families.size(), 0.0), asked(families.size(), 0.0);
  const Policy policy(agent.online(), encoder.config());
  GreedyJudge judge(policy, mdp, safeguards);
  for (const ValidationQuery& q : queries) {
    const StepResult r = judge(*q.grid, q.start, q.goal);
    tally(e, r);
    const auto f = std::find(families.begin(), families.end(), q.family) - families.begin();
    if (static_cast<std::size_t>(f) == families.size()) continue;
    asked[f] += 1.0;
    reached[f] += r.reachedGoal;
  }
  for (std::size_t f = 0; f < families.size(); ++f)
    e.familySuccess.push_back(asked[f] > 0 ? reached[f] / asked[f]
                                           : std::numeric_limits<double>::quiet_NaN());
  if (!queries.empty()) normalise(e, queries.size());
  return e;
}

}  // namespace ompl_dqn::learning
