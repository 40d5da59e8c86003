// ompl_dqn_controls: the non-learned controls' success on paper worlds, outside the test suite because it
// reports figures. For N solvable complex and simple worlds (corner query, seed 2025): GridGreedy and
// GridWindow (radius 4, visited penalty 0, 0.5, 1), plain greedy and with the planner's safeguards (no
// fallback): success rate and median length / optimal.
// Run: build/bench/ompl_dqn_controls [--maps N]

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

int main(int argc, char** argv) {
  int count = 1000;
  if (argc == 3 && std::strcmp(argv[1], "--maps") == 0) {
    count = std::atoi(argv[2]);
  } else if (argc != 1) {
    std::fprintf(stderr, "usage: ompl_dqn_controls [--maps N]\n");
    return 2;
  }
  if (count < 1 || count > 100000) {
    std::fprintf(stderr, "ompl_dqn_controls: --maps must be in [1, 100000]\n");
    return 2;
  }
  std::printf(
      "| worlds | control | plain greedy | length | with safeguards | length |\n|---|---|---|---|---|---|\n");
  for (const auto& [kind, options] :
       {std::pair{"complex", maps::complexWorld()}, std::pair{"simple", maps::simpleWorld()}}) {
    maps::RandomWorldOptions o = options;
    o.solvableOnly = true;
    maps::Rng rng(2025);
    std::vector<maps::RandomWorld> worlds;
    for (int i = 0; i < count; ++i) worlds.push_back(maps::generateRandomWorld(o, rng));
    const struct {
      const char* name;
      ActionScorer score;
    } controls[] = {{"GridGreedy", greedyDistanceScores},
                    {"GridWindow", WindowSearchScorer(4, 0.0)},
                    {"GridWindow penalty 0.5", WindowSearchScorer(4, 0.5)},
                    {"GridWindow penalty 1", WindowSearchScorer(4, 1.0)}};
    for (const auto& c : controls) {
      const PolicyOutcome plain = evaluatePolicy(worlds, c.score, plainGreedy());
      const PolicyOutcome safe = evaluatePolicy(worlds, c.score, plannerSafeguards());
      std::printf("| %d %s | %s | %.1f %% | %.3f | %.1f %% | %.3f |\n", count, kind, c.name,
                  100.0 * plain.successRate(), plain.medianLengthRatio(), 100.0 * safe.successRate(),
                  safe.medianLengthRatio());
    }
  }
  return 0;
}
