// One state validity check and one motion check through OMPL's SpaceInformation on a paper world.
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>

#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/GridSetup.h"

using namespace ompl_dqn;
namespace ob = ompl::base;

namespace {

ompl::geometric::SimpleSetupPtr setup() {
  maps::Rng rng(3);
  maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
  auto ss = plugin::makeGridSetup(std::make_shared<maps::OccupancyGrid>(std::move(w.grid)), w.start, w.goal);
  ss->getSpaceInformation()->setup();
  return ss;
}

std::vector<ob::ScopedState<>> samples(const ob::SpaceInformationPtr& si, std::size_t n) {
  auto sampler = si->allocStateSampler();
  std::vector<ob::ScopedState<>> out;
  for (std::size_t i = 0; i < n; ++i) {
    out.emplace_back(si);
    sampler->sampleUniform(out.back().get());
  }
  return out;
}

void stateValidity(benchmark::State& state) {
  auto ss = setup();
  const auto si = ss->getSpaceInformation();
  const auto pts = samples(si, 1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(si->isValid(pts[i++ & 1023].get()));
}

// Segments of a given length (metres) in random directions from random states.
void motion(benchmark::State& state) {
  auto ss = setup();
  const auto si = ss->getSpaceInformation();
  const auto pts = samples(si, 1024);
  const double len = static_cast<double>(state.range(0));
  std::vector<ob::ScopedState<>> ends;
  for (std::size_t k = 0; k < pts.size(); ++k) {
    ends.emplace_back(si);
    const double a = 0.7 * k;
    ends.back()[0] = pts[k][0] + len * std::cos(a);
    ends.back()[1] = pts[k][1] + len * std::sin(a);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    benchmark::DoNotOptimize(si->checkMotion(pts[k].get(), ends[k].get()));
  }
}

}  // namespace

BENCHMARK(stateValidity)->Name("StateValidity/paper20x20");
BENCHMARK(motion)->Name("MotionCheck/paper20x20/length")->Arg(1)->Arg(5)->Arg(20);
