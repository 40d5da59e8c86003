// ompl_dqn_stress: the planners under stress, outside the test suite because it measures time and memory.
//  1. ompl::tools::Benchmark with a 1 ms limit and thousands of runs: the slowest run's overshoot past the
//  limit,
//     and the resident memory at the first and last tenth of the runs.
//  2. solve/clear cycles on one SimpleSetup: the same path every time, and memory across cycles.
//  3. one DQNPlanner per thread on the same queries: the same paths as one thread.
// Exits 1 when a check fails (overshoot above --margin, memory growth above --growth-kb, differing paths).
// Run: build/bench/ompl_dqn_stress [--runs N] [--margin-ms M] [--model FILE]

#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/GridSetup.h"
#include "ompl_dqn/plugin/PlannerFactory.h"

using namespace ompl_dqn;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace {

long residentKb() {
  std::ifstream in("/proc/self/statm");
  long pages = 0, resident = 0;
  in >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

std::vector<maps::WorldPoint> pathOf(const og::SimpleSetup& ss) {
  std::vector<maps::WorldPoint> p;
  if (!ss.haveSolutionPath()) return p;
  for (const ob::State* s : ss.getSolutionPath().getStates()) p.push_back(plugin::toWorld(s));
  return p;
}

bool samePath(const std::vector<maps::WorldPoint>& a, const std::vector<maps::WorldPoint>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  return true;
}

// A model file for the DQN planner when none is given: an untrained network (its scores are arbitrary; the
// fallback search still makes the planner complete, which is what the stress needs).
std::string untrainedModel() {
  learning::Model m;
  std::mt19937_64 rng(1);
  m.network =
      learning::Mlp({learning::ObservationEncoder(m.encoder).size(), 128, 128, learning::kActions}, rng);
  const std::string file = (std::filesystem::temp_directory_path() / "ompl_dqn_stress.model").string();
  learning::saveModel(m, file);
  return file;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 2000, cycles = 1000, threads = 4, size = 64;
  double marginMs = 2.0, growthKb = 1024, growthPerRun = 2048;
  std::string model;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i];
    if (k == "--runs")
      runs = std::atoi(argv[i + 1]);
    else if (k == "--cycles")
      cycles = std::atoi(argv[i + 1]);
    else if (k == "--threads")
      threads = std::atoi(argv[i + 1]);
    else if (k == "--size")
      size = std::atoi(argv[i + 1]);
    else if (k == "--margin-ms")
      marginMs = std::atof(argv[i + 1]);
    else if (k == "--growth-kb")
      growthKb = std::atof(argv[i + 1]);
    else if (k == "--model")
      model = argv[i + 1];
    else {
      std::cerr << "ompl_dqn_stress: unknown option " << k << "\n";
      return 2;
    }
  }
  if (runs < 10 || cycles < 10 || threads < 1 || size < 8) {
    std::cerr << "ompl_dqn_stress: --runs and --cycles must be >= 10, --threads >= 1, --size >= 8\n";
    return 2;
  }
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  if (model.empty()) model = untrainedModel();
  int failures = 0;

  maps::Rng rng(11);
  maps::RandomWorldOptions o;
  o.width = o.height = size;
  o.obstacles = size * size * 15 / 100;
  o.solvableOnly = true;
  const maps::RandomWorld w = maps::generateRandomWorld(o, rng);
  const auto grid = std::make_shared<maps::OccupancyGrid>(w.grid);

  // 1. The Benchmark at 1 ms.
  {
    auto ss = plugin::makeGridSetup(grid, w.start, w.goal);
    ompl::tools::Benchmark b(*ss, "stress");
    b.addPlanner(plugin::makeDqnPlanner("DQNPlanner", model, false, ss->getSpaceInformation()));
    b.addPlanner(plugin::makePlanner("GridGreedy", ss->getSpaceInformation()));
    b.addPlanner(plugin::makePlanner("GridAStar", ss->getSpaceInformation()));
    b.addPlanner(plugin::makePlanner("RRTConnect", ss->getSpaceInformation()));
    std::vector<long> rss;
    int run = 0;
    b.setPostRunEvent([&](const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties&) {
      if (++run % (runs / 10) == 0) rss.push_back(residentKb());
    });
    ompl::tools::Benchmark::Request req(0.001, 4096.0, static_cast<unsigned>(runs), 0.5, false, false, false);
    b.benchmark(req);
    std::cout << "Benchmark, " << size << " x " << size << " world, 1 ms limit, " << runs
              << " runs per planner:\n";
    for (const auto& p : b.getRecordedExperimentData().planners) {
      std::vector<double> times;
      std::size_t solved = 0;
      for (const auto& r : p.runs) {
        times.push_back(std::stod(r.at("time REAL")));
        solved += r.count("solved BOOLEAN") && r.at("solved BOOLEAN") == "1";
      }
      std::sort(times.begin(), times.end());
      const double worst = times.back(), median = times[times.size() / 2],
                   p999 = times[std::min(times.size() - 1, times.size() * 999 / 1000)];
      const double over = (worst - 0.001) * 1000.0;
      const bool ok = over <= marginMs;
      failures += !ok;
      std::cout << "  " << std::left << std::setw(12) << p.name << " runs " << p.runs.size() << ", solved "
                << solved << ", median " << std::fixed << std::setprecision(3) << median * 1000.0
                << " ms, 99.9 % " << p999 * 1000.0 << " ms, slowest " << worst * 1000.0
                << " ms (over the limit by " << std::max(0.0, over) << " ms, margin " << marginMs << ") "
                << (ok ? "ok" : "FAIL") << "\n";
    }
    // Memory: the last tenth against the first, across all planners' runs. The Benchmark itself keeps every
    // run's properties (a few hundred bytes of strings a run), so the check is per run.
    const long growth = rss.size() >= 2 ? rss.back() - rss.front() : 0;
    const double perRun = 1024.0 * growth / (0.9 * 4 * runs);
    const bool ok = perRun <= growthPerRun;
    failures += !ok;
    std::cout << "  resident memory " << rss.front() << " kB after the first tenth of runs, " << rss.back()
              << " kB at the end: " << std::setprecision(0) << perRun << " bytes a run (limit "
              << growthPerRun << ", the Benchmark's own run records included) " << (ok ? "ok" : "FAIL")
              << "\n";
  }

  // 2. solve/clear cycles: each planner, one SimpleSetup, the same answer every time.
  for (const std::string name : {"DQNPlanner", "GridGreedy", "GridAStar"}) {
    auto ss = plugin::makeGridSetup(grid, w.start, w.goal);
    ss->setPlanner(name == "DQNPlanner"
                       ? plugin::makeDqnPlanner(name, model, false, ss->getSpaceInformation())
                       : plugin::makePlanner(name, ss->getSpaceInformation()));
    ss->solve(1.0);
    const auto first = pathOf(*ss);
    long start = 0;
    int differ = 0;
    for (int c = 0; c < cycles; ++c) {
      ss->clear();
      ss->solve(1.0);
      differ += !samePath(first, pathOf(*ss));
      if (c == cycles / 10) start = residentKb();
    }
    const long growth = residentKb() - start;
    const bool ok = differ == 0 && growth <= growthKb;
    failures += !ok;
    std::cout << "solve/clear x " << cycles << ", " << name << ": " << differ
              << " differing paths, memory growth " << growth << " kB " << (ok ? "ok" : "FAIL") << "\n";
  }

  // 3. Threads: each its own SimpleSetup and DQNPlanner, the same 50 queries.
  {
    maps::Rng qrng(5);
    std::vector<maps::RandomWorld> worlds;
    maps::RandomWorldOptions q = maps::complexWorld();
    q.solvableOnly = true;
    for (int i = 0; i < 50; ++i) worlds.push_back(maps::generateRandomWorld(q, qrng));
    const auto solveAll = [&](std::vector<std::vector<maps::WorldPoint>>& out) {
      out.clear();
      for (const auto& world : worlds) {
        auto ss =
            plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(world.grid), world.start, world.goal);
        ss->setPlanner(plugin::makeDqnPlanner("DQNPlanner", model, false, ss->getSpaceInformation()));
        ss->solve(1.0);
        out.push_back(pathOf(*ss));
      }
    };
    std::vector<std::vector<maps::WorldPoint>> reference;
    solveAll(reference);
    std::vector<std::vector<std::vector<maps::WorldPoint>>> got(threads);
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back([&, t] { solveAll(got[t]); });
    for (auto& t : pool) t.join();
    int differ = 0;
    for (const auto& g : got)
      for (std::size_t i = 0; i < worlds.size(); ++i) differ += !samePath(reference[i], g[i]);
    failures += differ != 0;
    std::cout << threads << " threads x " << worlds.size() << " queries, one DQNPlanner each: " << differ
              << " paths differ from one thread's " << (differ == 0 ? "ok" : "FAIL") << "\n";
  }
  std::cout << (failures ? "FAILED: " + std::to_string(failures) + " check(s)"
                         : std::string("all checks passed"))
            << "\n";
  return failures ? 1 : 0;
}
