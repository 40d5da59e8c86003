#include "ompl_dqn/learning/Evaluation.h"

namespace ompl_dqn::learning {

std::vector<maps::RandomWorld> evaluationWorlds(int count, std::uint64_t seed, int obstacles) {
  std::vector<maps::RandomWorld> worlds;
  maps::Rng rng(seed);
  for (int i = 0; i < count; ++i) {
    maps::RandomWorldOptions o = i % 2 == 0 ? maps::complexWorld() : maps::simpleWorld();
    if (obstacles > 0) o.obstacles = obstacles;
    o.solvableOnly = true;
    worlds.push_back(maps::generateRandomWorld(o, rng));
  }
  return worlds;
}

Evaluation evaluateGreedy(const DqnAgent& agent, const ObservationEncoder& encoder,
                          const std::vector<maps::RandomWorld>& worlds, const MdpConfig& mdp) {
  Evaluation e;
  if (worlds.empty()) return e;
  std::vector<float> obs(static_cast<std::size_t>(encoder.size()));
  for (const maps::RandomWorld& w : worlds) {
    GridMdp m(w.grid, w.start, w.goal, mdp);
    StepResult r;
    while (!m.done()) {
      encoder.encode(m, obs.data());
      r = m.step(agent.greedyAction(obs.data()));
    }
    e.success += r.reachedGoal;
    e.collision += r.collided;
    e.truncated += r.truncated;
  }
  const double n = static_cast<double>(worlds.size());
  e.success /= n;
  e.collision /= n;
  e.truncated /= n;
  return e;
}

}  // namespace ompl_dqn::learning
