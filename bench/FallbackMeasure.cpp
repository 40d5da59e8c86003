// ompl_dqn_fallback: the complete mode's length and work against GridAStar, outside the test suite because it
// reports figures. On N solvable complex paper worlds (corner query), for each scorer (an untrained network
// of the default shape with a fixed seed, GridGreedy's distance, GridWindow's window search) and each weight:
//   - the fallback alone (one greedy step, then weighted A* from the start): median and 95th percentile
//     length / optimal, median expansions;
//   - the planner as users run it (safeguarded rollout, fallback when it fails): the same figures;
// beside GridAStar's (optimal A*) and plain weighted A*'s median expansions.
// --size S (other than 20) uses S x S worlds at 15 % obstacles instead, still corner to corner.
// Run: build/bench/ompl_dqn_fallback [--maps N] [--size S] [--model FILE]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

struct Figures {
  std::vector<double> ratios, expansions;
  int reached{0}, fallbacks{0};
};

Figures measure(const std::vector<maps::RandomWorld>& worlds, const std::vector<double>& optimal,
                const ActionScorer& score, const RolloutOptions& options) {
  Figures f;
  for (std::size_t i = 0; i < worlds.size(); ++i) {
    const maps::RandomWorld& w = worlds[i];
    const RolloutResult r = rollout(w.grid, w.start, w.goal, score, options);
    if (!r.reached) continue;
    ++f.reached;
    f.fallbacks += r.fallbackUsed;
    f.ratios.push_back(pathLength(r.path) / optimal[i]);
    if (r.fallbackUsed) f.expansions.push_back(static_cast<double>(r.expansions));
  }
  return f;
}

void print(const char* scorer, const char* mode, double weight, const Figures& f, std::size_t n) {
  std::printf("| %s | %s | %.2f | %d/%zu | %d | %.3f | %.3f | %.0f |\n", scorer, mode, weight, f.reached, n,
              f.fallbacks, quantile(f.ratios, 0.5), quantile(f.ratios, 0.95), quantile(f.expansions, 0.5));
}

}  // namespace

int main(int argc, char** argv) {
  int count = 200, size = 20;
  std::string model;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--maps") == 0) {
      count = std::atoi(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--size") == 0) {
      size = std::atoi(argv[i + 1]);
    } else if (std::strcmp(argv[i], "--model") == 0) {
      model = argv[i + 1];
    } else {
      std::fprintf(stderr, "usage: ompl_dqn_fallback [--maps N] [--size S] [--model FILE]\n");
      return 2;
    }
  }
  if (count < 1 || count > 100000 || size < 4 || size > 2048) {
    std::fprintf(stderr, "ompl_dqn_fallback: --maps must be in [1, 100000] and --size in [4, 2048]\n");
    return 2;
  }
  maps::Rng rng(2024);
  maps::RandomWorldOptions wo = maps::complexWorld();
  wo.solvableOnly = true;
  if (size != 20) {
    wo.width = wo.height = size;
    wo.obstacles = size * size * 15 / 100;
  }
  std::vector<maps::RandomWorld> worlds;
  std::vector<double> optimal, astarExp, weightedExp;
  maps::GridSearch search;
  for (int i = 0; i < count; ++i) {
    worlds.push_back(maps::generateRandomWorld(wo, rng));
    const maps::SearchResult a = search.astar(worlds.back().grid, worlds.back().start, worlds.back().goal);
    optimal.push_back(a.length);
    astarExp.push_back(static_cast<double>(a.expansions));
    weightedExp.push_back(static_cast<double>(
        search.astar(worlds.back().grid, worlds.back().start, worlds.back().goal, 1.5).expansions));
  }
  std::printf(
      "%d solvable %d x %d worlds, %d obstacles, corner query. GridAStar median expansions %.0f; "
      "plain weighted A* (w 1.5) %.0f\n\n",
      count, size, size, wo.obstacles, quantile(astarExp, 0.5), quantile(weightedExp, 0.5));
  std::printf("| scorer | mode | w | reached | fallbacks | median ratio | p95 ratio | median expansions |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");

  std::mt19937_64 netRng(5);
  Model m;
  if (!model.empty()) {
    m = loadModel(model);
  } else {
    m.network = Mlp({ObservationEncoder(m.encoder).size(), 128, 128, kActions}, netRng);
  }
  const ObservationEncoder encoder(m.encoder);
  const DqnAgent agent(m.network, AgentConfig{});
  const struct {
    const char* name;
    ActionScorer score;
  } scorers[] = {{model.empty() ? "untrained network" : "model", networkScorer(agent, encoder)},
                 {"GridGreedy", greedyDistanceScores},
                 {"GridWindow", WindowSearchScorer(4)}};
  for (const auto& s : scorers)
    for (double w : {1.0, 1.5}) {
      RolloutOptions alone = plannerSafeguards();
      alone.fallback = true;
      alone.fallbackWeight = w;
      alone.maxSteps = 1;
      print(s.name, "fallback alone", w, measure(worlds, optimal, s.score, alone), worlds.size());
      RolloutOptions planner = alone;
      planner.maxSteps = 0;
      print(s.name, "rollout + fallback", w, measure(worlds, optimal, s.score, planner), worlds.size());
    }
  return 0;
}
