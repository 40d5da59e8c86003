// Reading and projecting OctoMap's example scan geb079.bt (Debian's liboctomap-dev).
#include <benchmark/benchmark.h>

#include "ompl_dqn/maps/OctoMapProjection.h"

using namespace ompl_dqn::maps;

static void projectGeb079(benchmark::State& state) {
  const std::string file = findGeb079();
  OctoMapProjection p;
  p.zmin = 0.2;
  p.zmax = 1.5;
  std::size_t cells = 0;
  for (auto _ : state) cells = readOctoMap(file, p).size();
  state.counters["cells"] = static_cast<double>(cells);
}
BENCHMARK(projectGeb079)->Name("OctoMapProjection/geb079")->Unit(benchmark::kMillisecond);
