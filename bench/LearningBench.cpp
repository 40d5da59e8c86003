// The learner's hot paths: one training update, one greedy action, one batch draw (uniform vs screened); the
// update, the greedy action and the batch forward with the plain and the dueling head.
#include <benchmark/benchmark.h>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/learning/QuantizedNetwork.h"
#include "ompl_dqn/learning/Screening.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

// A buffer filled by random-action episodes on paper worlds, so that screening codes are realistic.
const TransitionStore& realisticStore() {
  static const TransitionStore store = [] {
    const ObservationEncoder enc;
    TransitionStore s(20000, enc.size());
    maps::Rng rng(1);
    std::vector<float> o(enc.size()), o2(enc.size());
    while (s.size() < s.capacity()) {
      const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
      GridMdp m(w.grid, w.start, w.goal);
      enc.encode(m, o.data());
      while (!m.done() && s.size() < s.capacity()) {
        const int a = static_cast<int>(maps::uniformBelow(rng, 8));
        const std::uint8_t code = screeningCode(w.grid, m.agent());
        const StepResult r = m.step(a);
        enc.encode(m, o2.data());
        s.push({o.data(), o2.data(), a, static_cast<float>(r.reward), r.terminal ? 0.0f : 0.97f, code});
        std::swap(o, o2);
      }
    }
    return s;
  }();
  return store;
}

void update(benchmark::State& state) {
  const TransitionStore& store = realisticStore();
  std::mt19937_64 rng(2);
  AgentConfig c;
  c.doubleDqn = state.range(0) != 0;
  c.dueling = state.range(1) != 0;
  DqnAgent agent(store.observationSize(), c, rng);
  UniformReplay replay;
  std::vector<std::vector<std::size_t>> batches(64);
  for (auto& b : batches) replay.sample(store, 64, rng, b);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(agent.update(store, batches[i++ % batches.size()]).loss);
}

// Arg: 0 the plain head, 1 the dueling head.
AgentConfig withHead(const benchmark::State& state) {
  AgentConfig c;
  c.dueling = state.range(0) != 0;
  return c;
}

void greedyAction(benchmark::State& state) {
  const ObservationEncoder enc;
  std::mt19937_64 rng(3);
  DqnAgent agent(enc.size(), withHead(state), rng);
  maps::Rng wr(4);
  const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), wr);
  const GridMdp m(w.grid, w.start, w.goal);
  std::vector<float> o(enc.size());
  for (auto _ : state) {
    enc.encode(m, o.data());
    benchmark::DoNotOptimize(agent.greedyAction(o.data()));
  }
}

// Arg: 0 Precision::Float32 (the reference), 1 Precision::Int8 (the planner's default).
Precision precisionArg(const benchmark::State& state) {
  return state.range(0) != 0 ? Precision::Int8 : Precision::Float32;
}

// The shipped model's observation at a paper world's start cell (canonical frame, window prior).
std::vector<float> shippedObservation(const ObservationEncoder& enc) {
  maps::Rng wr(4);
  const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), wr);
  const std::vector<std::uint16_t> visits(w.grid.size(), 0);
  std::vector<float> o(enc.size());
  enc.encode(w.grid, w.start, w.goal, visits, o.data());
  return o;
}

// The shipped model's forward pass alone on one observation: arg 0 the fp32 Mlp::predictSample, 1 the int8
// QuantizedNetwork on the portable kernel, 2 on the AVX2 kernel (skipped where the CPU lacks it).
void forwardShipped(benchmark::State& state) {
  const Model model = loadModel(OMPL_DQN_SHIPPED_MODEL);
  const ObservationEncoder enc(model.encoder);
  const std::vector<float> o = shippedObservation(enc);
  float q[kActions];
  if (state.range(0) == 0) {
    std::vector<Matrix> layers;
    Matrix last;
    for (auto _ : state) {
      model.network.predictSample(o.data(), q, layers, last);
      benchmark::DoNotOptimize(q);
    }
    return;
  }
  QuantizedNetwork net(model.network);
  const auto kernel =
      state.range(0) == 1 ? QuantizedNetwork::Kernel::Portable : QuantizedNetwork::Kernel::Avx2;
  if (!QuantizedNetwork::kernelAvailable(kernel)) {
    state.SkipWithError("this CPU has no AVX2");
    return;
  }
  net.setKernel(kernel);
  for (auto _ : state) {
    net.predictSample(o.data(), q);
    benchmark::DoNotOptimize(q);
  }
  state.counters["weight_KB"] = static_cast<double>(net.parameterBytes()) / 1024.0;
}

// The learned planner's step as DQNPlanner takes it: Policy::scores (encode in the canonical frame with the
// window prior, forward, map back to world moves) of the shipped model, on a paper world's start cell; arg:
// the precision (precisionArg).
void plannerStep(benchmark::State& state) {
  const Policy policy = Policy::load(OMPL_DQN_SHIPPED_MODEL, precisionArg(state));
  maps::Rng wr(4);
  const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), wr);
  const std::vector<std::uint16_t> visits(w.grid.size(), 0);
  float scores[kActions];
  for (auto _ : state) {
    policy.scores(w.grid, w.start, w.goal, visits, scores);
    benchmark::DoNotOptimize(scores);
  }
}

// Rolls \p policy out with DQNPlanner's safeguards on \p worlds in turn, one rollout an iteration, and
// reports the time per rollout step (counter "step").
void rolloutSteps(benchmark::State& state, const Policy& policy,
                  const std::vector<maps::RandomWorld>& worlds) {
  RolloutOptions options = plannerSafeguards();
  options.tieFrame = policy.tieFrame();
  const ActionScorer scorer = policy.scorer();
  RolloutWorkspace workspace;  // as the planner keeps it from solve to solve
  std::size_t i = 0;
  double steps = 0.0;
  for (auto _ : state) {
    const maps::RandomWorld& w = worlds[i++ % worlds.size()];
    const RolloutResult r = rollout(w.grid, w.start, w.goal, scorer, options, {}, workspace);
    steps += r.steps;
    benchmark::DoNotOptimize(r.path.data());
  }
  state.counters["step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The learned planner's step inside its rollout (scores, move order, safeguards, bookkeeping): the shipped
// model rolled out with DQNPlanner's safeguards over 50 paper worlds (complex, seed 4), corner to corner; the
// counter step is the time per rollout step; arg: the precision (precisionArg).
void plannerRollout(benchmark::State& state) {
  rolloutSteps(state, Policy::load(OMPL_DQN_SHIPPED_MODEL, precisionArg(state)), protocolMaps(75, 50, 4));
}

// The same rollout of the shipped fast model (models/fast.model: no window prior, hidden layers of 64).
void plannerRolloutFast(benchmark::State& state) {
  rolloutSteps(state, Policy::load(OMPL_DQN_SHIPPED_FAST_MODEL), protocolMaps(75, 50, 4));
}

// The same rollout on side x side worlds at 15 % obstacles, corner to corner (4 solvable worlds): the time
// per step must not grow with the map (no per-step allocation, no O(map) work per step or per rollout: the
// visit counts are the workspace's, reset cell by cell).
void plannerRolloutLarge(benchmark::State& state) {
  const int side = static_cast<int>(state.range(0));
  maps::RandomWorldOptions o;
  o.width = o.height = side;
  o.obstacles = side * side * 15 / 100;
  o.solvableOnly = true;
  maps::Rng rng(9);
  std::vector<maps::RandomWorld> worlds;
  for (int k = 0; k < 4; ++k) worlds.push_back(maps::generateRandomWorld(o, rng));
  rolloutSteps(state, Policy::load(OMPL_DQN_SHIPPED_MODEL), worlds);
}

// One encode of the default observation: arg 0 the world frame; 1 the canonical frame off the octant borders
// (one symmetry qualifies); 2 the canonical frame on a border (the paper's corner query lies on the
// diagonal: two views are compared).
void encode(benchmark::State& state) {
  EncoderConfig c;
  c.canonicalFrame = state.range(0) != 0;
  const ObservationEncoder enc(c);
  maps::Rng wr(4);
  const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), wr);
  const maps::Cell goal = state.range(0) == 2 ? w.goal : maps::Cell{w.goal.x, w.goal.y + 3};
  const GridMdp m(w.grid, w.start, goal);
  std::vector<float> o(enc.size());
  for (auto _ : state) {
    enc.encode(m, o.data());
    benchmark::DoNotOptimize(o.data());
  }
}

// One GridWindow step's scores (Dijkstra inside the 9 x 9 window, visited penalty 0.5). Arg 0: at an interior
// cell of a paper world (20 x 20, whose windows partly leave the map); arg 1: at every free cell of the
// middle 50 x 50 of a 256 x 256 world with 15 % obstacles in turn (whole windows on the map, as on large
// maps), the goal at its far corner; the time is per search.
void windowScores(benchmark::State& state) {
  maps::Rng wr(4);
  maps::RandomWorldOptions large;
  large.width = large.height = 256;
  large.obstacles = 256 * 256 * 15 / 100;
  large.solvableOnly = true;
  const maps::RandomWorld w =
      maps::generateRandomWorld(state.range(0) == 0 ? maps::complexWorld() : large, wr);
  const std::vector<std::uint16_t> visits(w.grid.size(), 0);
  WindowSearchScorer window(4, 0.5);
  std::vector<maps::Cell> agents;
  if (state.range(0) == 0) {
    maps::Cell agent{10, 9};
    while (!w.grid.isFree(agent)) ++agent.x;
    agents.push_back(agent);
  } else {
    for (int y = 103; y < 153; ++y)
      for (int x = 103; x < 153; ++x)
        if (w.grid.isFree({x, y})) agents.push_back({x, y});
  }
  float s[kActions];
  std::size_t next = 0;
  for (auto _ : state) {
    window(w.grid, agents[next], w.goal, visits, s);
    benchmark::DoNotOptimize(s);
    next = next + 1 == agents.size() ? 0 : next + 1;
  }
}

// The window prior's searches as the planner asks them: the shipped model rolled out with DQNPlanner's
// safeguards (arg 0: 50 paper worlds, corner to corner; arg 1: 20 maps of each generated family at 32 x 32,
// one query each over free space), then each path walked again with its visit counts, one search (penalty
// kPriorVisitedPenalty) at every cell it scored. Unlike the single cell above, the branches see what a
// rollout gives them; the time is per search.
void windowScoresAlongRollouts(benchmark::State& state) {
  std::vector<maps::RandomWorld> worlds;
  if (state.range(0) == 0) {
    worlds = protocolMaps(75, 50, 4);
  } else {
    for (maps::MapFamily family : maps::allMapFamilies()) {
      std::vector<maps::RandomWorld> set = familyTestQueries(family, 32, 20, 4);
      worlds.insert(worlds.end(), set.begin(), set.end());
    }
  }
  const Policy policy = Policy::load(OMPL_DQN_SHIPPED_MODEL);
  RolloutOptions options = plannerSafeguards();
  options.tieFrame = policy.tieFrame();
  std::vector<std::vector<maps::Cell>> paths;
  for (const maps::RandomWorld& w : worlds)
    paths.push_back(rollout(w.grid, w.start, w.goal, policy.scorer(), options).path);
  WindowSearchScorer window(policy.encoderConfig().radius, kPriorVisitedPenalty);
  std::vector<std::uint16_t> visits;
  float s[kActions];
  double searches = 0.0;
  for (auto _ : state) {
    for (std::size_t i = 0; i < worlds.size(); ++i) {
      const maps::RandomWorld& w = worlds[i];
      visits.assign(w.grid.size(), 0);
      const std::vector<maps::Cell>& path = paths[i];
      ++visits[w.grid.index(path[0].x, path[0].y)];
      for (std::size_t k = 0; k + 1 < path.size(); ++k) {
        window(w.grid, path[k], w.goal, visits, s);
        benchmark::DoNotOptimize(s);
        ++visits[w.grid.index(path[k + 1].x, path[k + 1].y)];
      }
      searches += static_cast<double>(path.size() - 1);
    }
  }
  state.counters["search"] =
      benchmark::Counter(searches, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void forwardBatch(benchmark::State& state) {
  const ObservationEncoder enc;
  std::mt19937_64 rng(3);
  DqnAgent agent(enc.size(), withHead(state), rng);
  const Matrix x = Matrix::Random(enc.size(), 64);
  for (auto _ : state) benchmark::DoNotOptimize(agent.online().predict(x).data());
}

template <bool Screened>
void sample(benchmark::State& state) {
  const TransitionStore& store = realisticStore();
  std::mt19937_64 rng(5);
  std::unique_ptr<Replay> replay = makeReplay(Screened ? "screened" : "uniform");
  std::vector<std::size_t> batch;
  std::size_t drawn = 0, dropped = 0, kept = 0;
  for (auto _ : state) {
    const SampleStats s = replay->sample(store, 64, rng, batch);
    drawn += s.drawn;
    dropped += s.dropped;
    kept += batch.size();
  }
  state.counters["batch"] = static_cast<double>(kept) / state.iterations();
  state.counters["dropped"] = drawn ? static_cast<double>(dropped) / drawn : 0.0;
}

}  // namespace

// Args: Double DQN, dueling head.
BENCHMARK(update)
    ->Name("DqnUpdate/batch64_165-128-128-8")
    ->ArgNames({"double", "dueling"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({1, 1})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(encode)->Arg(0)->Arg(1)->Arg(2);
BENCHMARK(windowScores)->Name("WindowSearchScorer/radius4")->ArgName("map256")->Arg(0)->Arg(1);
BENCHMARK(windowScoresAlongRollouts)
    ->Name("WindowSearchScorer/prior_along_rollouts")
    ->ArgName("families32")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(forwardBatch)
    ->Name("Forward/batch64_165-128-128-8")
    ->ArgName("dueling")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(greedyAction)->Name("GreedyAction/encode+forward+argmax")->ArgName("dueling")->Arg(0)->Arg(1);
BENCHMARK(forwardShipped)
    ->Name("Forward/shipped_model")
    ->ArgName("fp32_int8portable_int8avx2")
    ->DenseRange(0, 2);
BENCHMARK(plannerStep)->Name("PlannerStep/shipped_model")->ArgName("int8")->Arg(0)->Arg(1);
BENCHMARK(plannerRollout)
    ->Name("PlannerStep/rollout_shipped_model")
    ->ArgName("int8")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(plannerRolloutFast)->Name("PlannerStep/rollout_fast_model")->Unit(benchmark::kMicrosecond);
BENCHMARK(plannerRolloutLarge)
    ->Name("PlannerStep/rollout_15pct")
    ->ArgName("side")
    ->Arg(20)
    ->Arg(256)
    ->Arg(1024)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(sample<false>)->Name("Sample/uniform_batch64");
BENCHMARK(sample<true>)->Name("Sample/screened_batch64");
