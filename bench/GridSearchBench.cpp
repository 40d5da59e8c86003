// Dijkstra and A* on the paper's 20 x 20 worlds and on a 1024 x 1024 world with 15 % obstacles.
#include <benchmark/benchmark.h>

#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn::maps;

namespace {

std::vector<RandomWorld> paperWorlds(int obstacles) {
  Rng rng(1);
  RandomWorldOptions o;
  o.obstacles = obstacles;
  o.solvableOnly = true;
  std::vector<RandomWorld> w;
  for (int i = 0; i < 64; ++i) w.push_back(generateRandomWorld(o, rng));
  return w;
}

const RandomWorld& bigWorld() {
  static const RandomWorld w = [] {
    Rng rng(2);
    RandomWorldOptions o;
    o.width = o.height = 1024;
    o.obstacles = static_cast<int>(0.15 * 1024 * 1024);
    o.solvableOnly = true;
    return generateRandomWorld(o, rng);
  }();
  return w;
}

template <bool AStar>
void paper(benchmark::State& state) {
  const auto worlds = paperWorlds(static_cast<int>(state.range(0)));
  GridSearch search;
  std::size_t i = 0, expansions = 0;
  for (auto _ : state) {
    const RandomWorld& w = worlds[i++ % worlds.size()];
    const SearchResult r =
        AStar ? search.astar(w.grid, w.start, w.goal) : search.dijkstra(w.grid, w.start, w.goal);
    expansions += r.expansions;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["expansions"] = benchmark::Counter(static_cast<double>(expansions) / state.iterations());
}

template <bool AStar>
void big(benchmark::State& state) {
  const RandomWorld& w = bigWorld();
  GridSearch search;
  std::size_t expansions = 0;
  for (auto _ : state) {
    const SearchResult r =
        AStar ? search.astar(w.grid, w.start, w.goal) : search.dijkstra(w.grid, w.start, w.goal);
    expansions = r.expansions;
    benchmark::DoNotOptimize(r.length);
  }
  state.counters["expansions"] = static_cast<double>(expansions);
}

}  // namespace

BENCHMARK(paper<false>)->Name("Dijkstra/paper20x20")->Arg(75)->Arg(40);
BENCHMARK(paper<true>)->Name("AStar/paper20x20")->Arg(75)->Arg(40);
BENCHMARK(big<false>)->Name("Dijkstra/1024x1024_15pct")->Unit(benchmark::kMillisecond);
BENCHMARK(big<true>)->Name("AStar/1024x1024_15pct")->Unit(benchmark::kMillisecond);
