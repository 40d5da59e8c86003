// ompl_dqn_targets: a model against the controls on the learned planner's targets (issue 11's T1, T2, T4),
// outside the test suite because it reports figures. Test maps come from --seed (never a training or a
// validation seed):
// - T1: N solvable paper worlds per kind (20 x 20, 75 and 40 obstacles), corner query: plain greedy and with
//   the planner's safeguards (no fallback).
// - T2/T4: N maps per generated family at each side, one query each over free space (drawQuery, at least
//   side / 4 apart): success with safeguards, its spread over the 8 octants of the goal's direction, and with
//   the fallback (weighted A*, w 1.5) the median and 95th-percentile length / optimal. T4's direction balance
//   is measured twice: over the drawn queries grouped by the octant of the goal's direction (each octant
//   holds other queries), and over the same queries under the grid's 8 symmetries (each octant holds every
//   query, turned into it: a policy that is exactly equivariant has one figure for all eight).
// Run: build/bench/ompl_dqn_targets --model FILE[@SCALE] [--maps N] [--sides 32,64] [--seed S]
// [--symmetries K] (K: the queries of each set also run under the 8 symmetries, default 200)
// --seed S draws the test maps (default kGeneralTestSeed; choose between candidates on another seed than the
// reported one). FILE@SCALE scales the network's last layer, the learned correction of a model with the
// window prior (0: the prior alone, GridWindow penalty 0.5): a diagnostic of what the correction adds.
// FILE[@SCALE]:int8 or :float32 chooses the forward pass (default float32, the reference; DQNPlanner runs
// int8): give the model twice, e.g. --model M:float32 --model M:int8, for both rows in one table.
// --upscale K (default 1) draws every generated map and geb079 at K x K cells a cell, the query at the
// centre cells of its blocks (T1's worlds stay 20 x 20): the same places at a finer resolution, as a user's
// map at 0.05 m is a 0.1 m map at K = 2, to measure how the window's view of the same obstacles carries
// over. The step limit grows with the sides, 4 (W + H).
// --step-limit K (default 1) runs every rollout with K times the planner's step limit, K * 4 (W + H): a
// diagnostic of how many failures are the step budget running out while the policy still explores (the
// planner's parameter max_steps), not a policy stuck for good; the complete mode's detour limit is unchanged.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/MapMixture.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/OctoMapProjection.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

int upscale = 1;  // --upscale: cells per cell of the drawn maps, each way

// \p w at upscale x upscale cells a cell (maps::refineGrid), its start and goal at the centre cells of their
// blocks.
maps::RandomWorld upscaled(const maps::RandomWorld& w) {
  if (upscale == 1) return w;
  maps::RandomWorld out;
  out.grid = maps::refineGrid(w.grid, upscale);
  out.start = maps::refineCell(w.start, upscale);
  out.goal = maps::refineCell(w.goal, upscale);
  return out;
}

std::vector<maps::RandomWorld> upscaled(std::vector<maps::RandomWorld> worlds) {
  for (maps::RandomWorld& w : worlds) w = upscaled(w);
  return worlds;
}

int stepLimit = 1;  // --step-limit: the rollouts' step limit in units of the planner's, 4 (W + H)

// \p options with the step limit --step-limit times the planner's on \p grid (as they are without it).
RolloutOptions limited(RolloutOptions options, const maps::OccupancyGrid& grid) {
  if (stepLimit > 1) options.maxSteps = stepLimit * 4 * (grid.width() + grid.height());
  return options;
}

std::uint64_t testSeed = kGeneralTestSeed;  // --seed
int symmetryQueries = 200;                  // --symmetries

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
}

// The octants' success rates as "lo-hi %": reached[o] of total[o] queries.
std::string octantSpread(const double reached[8], const double total[8]) {
  double lo = 1.0, hi = 0.0;
  if (std::all_of(total, total + 8, [](double t) { return t <= 0.0; })) return "–";  // --symmetries 0
  for (int o = 0; o < 8; ++o)
    if (total[o] > 0) {
      const double r = reached[o] / total[o];
      lo = std::min(lo, r), hi = std::max(hi, r);
    }
  char text[32];
  std::snprintf(text, sizeof text, "%.1f-%.1f %%", 100.0 * lo, 100.0 * hi);
  return text;
}

// Counts a query whose goal lies at offset (dx, dy) from its start in the octants whose closure holds that
// direction: octant s is the one symmetry s takes into dx >= dy >= 0 (GridSymmetry.h). A direction on an
// octant border (an axis or a diagonal) counts half in each of its two octants, so that the 8 symmetric
// images of any query put weight 1 in every octant.
void countInOctants(int dx, int dy, bool reached, double reachedIn[8], double totalIn[8]) {
  const std::uint8_t set = canonicalSymmetries(dx, dy);
  int n = 0;
  for (int o = 0; o < 8; ++o) n += (set >> o) & 1;
  for (int o = 0; o < 8; ++o)
    if ((set >> o) & 1) {
      totalIn[o] += 1.0 / n;
      if (reached) reachedIn[o] += 1.0 / n;
    }
}

// The paired difference of two policies' successes on the same queries, in points, with its 95 % interval
// (normal approximation of the mean of the per-query differences, each -1, 0 or 1), as "+1.2 [-0.3, +2.7]".
std::string pairedDifference(const std::vector<char>& a, const std::vector<char>& b) {
  if (a.empty()) return "–";
  const double n = static_cast<double>(a.size());
  double sum = 0.0, squares = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = static_cast<double>(a[i]) - static_cast<double>(b[i]);
    sum += d;
    squares += d * d;
  }
  const double mean = sum / n;
  const double variance = n > 1 ? (squares - n * mean * mean) / (n - 1) : 0.0;
  const double half = 1.96 * std::sqrt(std::max(0.0, variance) / n);
  char text[64];
  std::snprintf(text, sizeof text, "%+.1f [%+.1f, %+.1f]", 100.0 * mean, 100.0 * (mean - half),
                100.0 * (mean + half));
  return text;
}

// One row per policy on a query set: success with safeguards, its spread over the 8 octants of the goal's
// direction (the drawn queries, then the same queries under all 8 symmetries of the grid, so that every
// octant holds every query, turned into it), and the complete mode's median and 95th-percentile length /
// optimal. The first \p controls policies are the controls; each other policy's row also holds its paired
// difference to the control that succeeds most often on the set, query by query.
void queryRows(const std::string& set, const std::vector<maps::RandomWorld>& worlds,
               const std::vector<TestedPolicy>& policies, std::size_t controls) {
  // The first --symmetries worlds, world k under symmetry s at 8 k + s.
  const std::size_t turnedWorlds = std::min(worlds.size(), static_cast<std::size_t>(symmetryQueries));
  std::vector<maps::RandomWorld> turned;
  turned.reserve(8 * turnedWorlds);
  for (std::size_t k = 0; k < turnedWorlds; ++k)
    for (int s = 0; s < kSymmetries; ++s) {
      const maps::RandomWorld& w = worlds[k];
      const int width = w.grid.width(), height = w.grid.height();
      turned.push_back({transformGrid(w.grid, s), transformCell(s, w.start, width, height),
                        transformCell(s, w.goal, width, height)});
    }
  std::vector<char> bestControl;  // per query: whether the most successful control reached the goal
  int bestControlSuccesses = -1;
  std::string bestControlName;
  for (std::size_t k = 0; k < policies.size(); ++k) {
    const TestedPolicy& p = policies[k];
    double reached[8] = {0}, total[8] = {0}, turnedReached[8] = {0}, turnedTotal[8] = {0};
    int successes = 0;
    // A set's maps (and their turned copies: W + H stays) share one size, and so one step limit.
    const RolloutOptions safe = limited(p.with(plannerSafeguards()), worlds.front().grid);
    const auto run = [&](const maps::RandomWorld& w) {
      return rollout(w.grid, w.start, w.goal, p.score, safe).reached;
    };
    // With safeguards (no fallback) a path ends at the goal exactly when it reached it.
    std::vector<std::vector<maps::Cell>> paths;
    const PolicyOutcome safeguarded = evaluatePolicy(worlds, p.score, safe, &paths);
    std::vector<char> success;
    success.reserve(worlds.size());
    for (std::size_t i = 0; i < worlds.size(); ++i) {
      const maps::RandomWorld& w = worlds[i];
      const bool ok = paths[i].back() == w.goal;
      countInOctants(w.goal.x - w.start.x, w.goal.y - w.start.y, ok, reached, total);
      successes += ok;
      success.push_back(ok);
    }
    std::string versus = "–";
    if (k < controls && successes > bestControlSuccesses) {
      bestControlSuccesses = successes;
      bestControl = success;
      bestControlName = p.name;
    } else if (k >= controls && !bestControl.empty()) {
      versus = pairedDifference(success, bestControl) + " vs " + bestControlName;
    }
    for (const maps::RandomWorld& w : turned)
      countInOctants(w.goal.x - w.start.x, w.goal.y - w.start.y, run(w), turnedReached, turnedTotal);
    RolloutOptions fb = safe;
    fb.fallback = true;
    const PolicyOutcome complete = evaluatePolicy(worlds, p.score, fb);
    std::printf("| %s | %s | %.1f %% | %.3f / %.3f | %s | %s | %s | %.1f %% | %.3f | %.3f |\n", set.c_str(),
                p.name.c_str(), 100.0 * successes / static_cast<double>(worlds.size()),
                percentile(safeguarded.lengthRatios, 0.5), percentile(safeguarded.lengthRatios, 0.95),
                versus.c_str(), octantSpread(reached, total).c_str(),
                octantSpread(turnedReached, turnedTotal).c_str(), 100.0 * complete.successRate(),
                complete.medianLengthRatio(), percentile(complete.lengthRatios, 0.95));
    std::fflush(stdout);
  }
}

const char* kQueryHeader =
    "| set | policy | with safeguards | safeguards: length / optimal, median / 95th percentile | "
    "minus the best control, points [95 % interval] | octant min-max | 8 symmetries: octant min-max | "
    "complete mode | median length / optimal | 95th percentile "
    "|\n|---|---|---|---|---|---|---|---|---|---|\n";

// What the columns of kQueryHeader hold.
void printQueryLegend() {
  std::printf(
      "Safeguards: length / optimal: over the queries the rollout with safeguards solves, its path's length "
      "over the grid optimum, median and 95th percentile (nearest rank; the complete mode's columns are over "
      "every query). "
      "Minus the best control: the policy's success with safeguards minus that of the control (GridGreedy, "
      "GridWindow or its penalty form) that succeeds most often on the set, query by query, with the 95 %% "
      "interval of that paired difference (normal approximation); above every control where the interval "
      "lies above 0. Octant min-max: the drawn queries grouped by the octant of the goal's direction. 8 "
      "symmetries: the "
      "first %d queries of the set under each of the grid's 8 rotations and reflections, so that every "
      "octant "
      "holds every one of them once (a query on an octant's border counts half in each of its two "
      "octants); an exactly equivariant policy has one figure for all eight. Complete mode: with the "
      "fallback (weighted A*, w 1.5).\n\n",
      symmetryQueries);
}

}  // namespace

int main(int argc, char** argv) {
  int count = 1000;
  std::vector<std::string> models;
  std::vector<int> sides{32, 64};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--maps" && i + 1 < argc) {
      count = std::atoi(argv[++i]);
    } else if (a == "--model" && i + 1 < argc) {
      models.push_back(argv[++i]);
    } else if (a == "--symmetries" && i + 1 < argc) {
      symmetryQueries = std::atoi(argv[++i]);
    } else if (a == "--upscale" && i + 1 < argc) {
      upscale = std::atoi(argv[++i]);
    } else if (a == "--step-limit" && i + 1 < argc) {
      stepLimit = std::atoi(argv[++i]);
    } else if (a == "--seed" && i + 1 < argc) {
      testSeed = std::strtoull(argv[++i], nullptr, 10);
    } else if (a == "--sides" && i + 1 < argc) {
      sides.clear();
      for (const char* p = argv[++i]; *p;) {
        sides.push_back(std::atoi(p));
        while (*p && *p != ',') ++p;
        if (*p == ',') ++p;
      }
    } else {
      std::fprintf(stderr,
                   "usage: ompl_dqn_targets [--model FILE[@SCALE][:int8|:float32]]... [--maps N] [--sides "
                   "32,64] [--seed S] "
                   "[--symmetries K] [--upscale K] [--step-limit K]\n");
      return 2;
    }
  }
  if (symmetryQueries < 0 || symmetryQueries > 100000) {
    std::fprintf(stderr, "ompl_dqn_targets: --symmetries must be in [0, 100000]\n");
    return 2;
  }
  if (upscale < 1 || upscale > maps::kMaxRefine) {
    std::fprintf(stderr, "ompl_dqn_targets: --upscale must be in [1, %d]\n", maps::kMaxRefine);
    return 2;
  }
  if (stepLimit < 1 || stepLimit > 64) {
    std::fprintf(stderr, "ompl_dqn_targets: --step-limit must be in [1, 64]\n");
    return 2;
  }
  if (count < 1 || count > 100000) {
    std::fprintf(stderr, "ompl_dqn_targets: --maps must be in [1, 100000]\n");
    return 2;
  }
  for (int s : sides)
    if (s < maps::kMinFamilySide || s > 256) {
      std::fprintf(stderr, "ompl_dqn_targets: --sides must be in [%d, 256]\n", maps::kMinFamilySide);
      return 2;
    }
  std::vector<Model> loaded;
  std::vector<Precision> precisions;
  std::vector<ObservationEncoder> encoders;
  std::vector<DqnAgent> agents;
  try {
    for (std::string f : models) {
      const auto colon = f.rfind(':');
      precisions.push_back(Precision::Float32);
      if (colon != std::string::npos) {
        precisions.back() = parsePrecision(f.substr(colon + 1));
        f = f.substr(0, colon);
      }
      const auto at = f.find('@');
      loaded.push_back(loadModel(f.substr(0, at)));
      if (at != std::string::npos) {
        const float scale = std::strtof(f.c_str() + at + 1, nullptr);
        auto& last = loaded.back().network.layers().back();
        last.w *= scale;
        last.b *= scale;
      }
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ompl_dqn_targets: %s\n", e.what());
    return 1;
  }
  encoders.reserve(loaded.size());
  agents.reserve(loaded.size());
  std::vector<TestedPolicy> policies = controlPolicies();
  const std::size_t controls = policies.size();
  for (std::size_t k = 0; k < loaded.size(); ++k) {
    encoders.emplace_back(loaded[k].encoder);
    agents.emplace_back(loaded[k].network, AgentConfig{});
    policies.push_back(modelPolicy(models[k], agents.back(), encoders.back(), precisions[k]));
  }

  std::string command = "build/bench/ompl_dqn_targets";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  std::printf(
      "# The learned planner against the controls\n\nMade by `%s`. GridWindow penalty 0.5 is the window "
      "control with a visited-cell penalty: the window prior the network starts from.\n\n",
      command.c_str());
  if (stepLimit > 1)
    std::printf(
        "Every rollout runs with %d times the planner's step limit, %d x 4 (W + H) steps (--step-limit %d); "
        "the complete mode's detour limit is unchanged.\n\n",
        stepLimit, stepLimit, stepLimit);
  std::printf("## T1: paper protocol, %d solvable worlds per kind, corner query (seed %llu)\n\n", count,
              static_cast<unsigned long long>(testSeed));
  std::printf("| worlds | policy | plain greedy | with safeguards | safeguards: median length |\n");
  std::printf("|---|---|---|---|---|\n");
  for (const auto& [kind, obstacles] : {std::pair{"complex", 75}, std::pair{"simple", 40}}) {
    const std::vector<maps::RandomWorld> worlds = protocolMaps(obstacles, count, testSeed);
    for (const TestedPolicy& p : policies) {
      const maps::OccupancyGrid& g = worlds.front().grid;  // every paper world is 20 x 20
      const PolicyOutcome plain = evaluatePolicy(worlds, p.score, limited(p.with(plainGreedy()), g));
      const PolicyOutcome safe = evaluatePolicy(worlds, p.score, limited(p.with(plannerSafeguards()), g));
      std::printf("| %s | %s | %.1f %% | %.1f %% | %.3f |\n", kind, p.name.c_str(),
                  100.0 * plain.successRate(), 100.0 * safe.successRate(), safe.medianLengthRatio());
    }
  }

  std::printf("\n## T2, T4: generated families, %d maps each, one query over free space (seed %llu)\n\n",
              count, static_cast<unsigned long long>(testSeed));
  if (upscale > 1)
    std::printf(
        "Every map and geb079 drawn at %d x %d cells a cell (--upscale %d): a family's side is its size "
        "before, "
        "and the query sits at the centre cells of its blocks.\n\n",
        upscale, upscale, upscale);
  printQueryLegend();
  std::printf("%s", kQueryHeader);
  for (int side : sides)
    for (maps::MapFamily family : maps::allMapFamilies()) {
      const std::vector<maps::RandomWorld> worlds =
          upscaled(familyTestQueries(family, side, count, testSeed));
      queryRows(maps::mapFamilyName(family) + " " + std::to_string(side) +
                    (upscale > 1 ? " x" + std::to_string(upscale) : ""),
                worlds, policies, controls);
    }

  const std::string geb = maps::findGeb079();
  if (geb.empty()) {
    std::printf("\n(T3 left out: OctoMap's geb079.bt is not installed; it comes with liboctomap-dev.)\n");
    return 0;
  }
  maps::OctoMapProjection band;
  band.zmin = kGeb079Zmin;
  band.zmax = kGeb079Zmax;
  maps::RandomWorld scan;
  scan.grid = maps::readOctoMap(geb, band);
  maps::Rng rng(testSeed);
  std::vector<maps::RandomWorld> pairs;
  for (int i = 0; i < 100; ++i) {
    maps::RandomWorld w = scan;
    const maps::Query q = maps::drawQuery(w.grid, rng, 8.0);
    w.start = q.start;
    w.goal = q.goal;
    pairs.push_back(upscaled(w));
  }
  std::printf(
      "\n## T3: geb079, z band [%.2f, %.2f) m, 100 random connected pairs at least 8 cells apart (seed "
      "%llu)\n\n",
      kGeb079Zmin, kGeb079Zmax, static_cast<unsigned long long>(testSeed));
  std::printf("%s", kQueryHeader);
  queryRows("geb079", pairs, policies, controls);
  return 0;
}
