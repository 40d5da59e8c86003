#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../maps/TempDir.h"
#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/WindowSearch.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

// A network whose layers output 0: its Q-values are the window prior itself.
DqnAgent priorOnly(const ObservationEncoder& encoder) {
  std::mt19937_64 rng(1);
  Mlp net({encoder.size(), 16, kActions}, rng);
  for (auto& l : net.layers()) l.w.setZero(), l.b.setZero();
  net.setInputSkip(encoder.config().priorOffset());
  return DqnAgent(net, AgentConfig{});
}

}  // namespace

TEST(WindowPrior, TheObservationsLastEightValuesAreGridWindowsScoresRelativeToTheBest) {
  EncoderConfig c;
  c.windowPrior = true;
  const ObservationEncoder encoder(c);
  EXPECT_EQ(encoder.size(), EncoderConfig{}.size() + kActions);
  EXPECT_EQ(c.priorOffset(), encoder.size() - kActions);
  EXPECT_EQ(EncoderConfig{}.priorOffset(), -1);
  maps::Rng rng(5);
  const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
  std::vector<std::uint16_t> visits(w.grid.size(), 0);
  visits[w.grid.index(1, 18)] = 2;  // a visited cell near the start: the prior's penalty sees it
  WindowSearchScorer control(c.radius, kPriorVisitedPenalty);
  std::vector<float> obs(static_cast<std::size_t>(encoder.size()));
  int checked = 0;
  for (const maps::Cell cell : {w.start, maps::Cell{5, 5}, maps::Cell{10, 12}, maps::Cell{18, 2}}) {
    if (!w.grid.isFree(cell)) continue;
    encoder.encode(w.grid, cell, w.goal, visits, obs.data());
    float scores[kActions], best = -INFINITY;
    control(w.grid, cell, w.goal, visits, scores);
    for (float s : scores) best = std::max(best, s);
    for (int a = 0; a < kActions; ++a) {
      const float expected =
          std::isfinite(scores[a]) ? std::max(scores[a] - best, -kPriorFloor) : -kPriorFloor;
      EXPECT_FLOAT_EQ(obs[static_cast<std::size_t>(c.priorOffset() + a)], expected) << "action " << a;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

TEST(WindowPrior, APriorRadiusSearchesThatSmallerWindowAndIsValidatedAgainstTheWindow) {
  // --prior-radius 1 in the 9 x 9 window: the prior's values are GridWindow's at radius 1 (each move's step,
  // its target's penalty and octile distance on), relative to the best; the rest of the observation is the
  // full-radius prior's.
  EncoderConfig full;
  full.windowPrior = true;
  EncoderConfig small = full;
  small.priorRadius = 1;
  EXPECT_EQ(small.priorSearchRadius(), 1);
  EXPECT_EQ(full.priorSearchRadius(), full.radius);
  EXPECT_EQ(ObservationEncoder(small).size(), ObservationEncoder(full).size());
  maps::Rng rng(5);
  const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
  std::vector<std::uint16_t> visits(w.grid.size(), 0);
  visits[w.grid.index(1, 18)] = 2;
  WindowSearchScorer control(1, kPriorVisitedPenalty);
  std::vector<float> a(static_cast<std::size_t>(ObservationEncoder(small).size())), b(a.size());
  int differ = 0, checked = 0;
  for (int y = 0; y < w.grid.height(); ++y)
    for (int x = 0; x < w.grid.width(); ++x) {
      if (!w.grid.isFree(x, y) || maps::Cell{x, y} == w.goal) continue;
      ObservationEncoder(small).encode(w.grid, {x, y}, w.goal, visits, a.data());
      ObservationEncoder(full).encode(w.grid, {x, y}, w.goal, visits, b.data());
      float scores[kActions], best = -INFINITY;
      control(w.grid, {x, y}, w.goal, visits, scores);
      for (float s : scores) best = std::max(best, s);
      for (int k = 0; k < kActions; ++k) {
        const float expected =
            std::isfinite(scores[k]) ? std::max(scores[k] - best, -kPriorFloor) : -kPriorFloor;
        ASSERT_FLOAT_EQ(a[static_cast<std::size_t>(small.priorOffset() + k)], expected) << x << "," << y;
      }
      EXPECT_TRUE(std::equal(a.begin(), a.begin() + small.priorOffset(), b.begin()));
      differ += !std::equal(a.begin() + small.priorOffset(), a.end(), b.begin() + full.priorOffset());
      ++checked;
    }
  EXPECT_GT(differ, 0);
  EXPECT_GT(checked, 100);
  EncoderConfig wide = full;
  wide.priorRadius = full.radius + 1;
  EXPECT_THROW(wide.validate(), std::invalid_argument);
  EncoderConfig noPrior;
  noPrior.priorRadius = 1;
  EXPECT_THROW(noPrior.validate(), std::invalid_argument);
}

TEST(WindowPrior, ANetworkThatOutputsZeroPlansExactlyAsGridWindowWithItsPenalty) {
  // The prior is where learning starts: with the layers at 0, the rollout is GridWindow's (penalty 0.5), cell
  // for cell, on 100 complex worlds; a random network's is not.
  EncoderConfig c;
  c.windowPrior = true;
  const ObservationEncoder encoder(c);
  const DqnAgent agent = priorOnly(encoder);
  maps::Rng rng(6);
  int differentWithRandomLayers = 0;
  std::mt19937_64 wrng(2);
  Mlp noisy({encoder.size(), 16, kActions}, wrng);
  for (auto& l : noisy.layers()) l.w *= 20.0f;
  noisy.setInputSkip(c.priorOffset());
  const DqnAgent random(noisy, AgentConfig{});
  for (int i = 0; i < 100; ++i) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
    const RolloutResult a =
        rollout(w.grid, w.start, w.goal, networkScorer(agent, encoder), plannerSafeguards());
    const RolloutResult b = rollout(w.grid, w.start, w.goal,
                                    WindowSearchScorer(c.radius, kPriorVisitedPenalty), plannerSafeguards());
    EXPECT_EQ(a.path, b.path) << "world " << i;
    differentWithRandomLayers +=
        rollout(w.grid, w.start, w.goal, networkScorer(random, encoder), plannerSafeguards()).path != b.path;
  }
  EXPECT_GT(differentWithRandomLayers, 10);
}

TEST(WindowPrior, RecordedInTheModelFileAndTheLoadedNetworkAddsIt) {
  TempDir dir;
  Model m;
  m.encoder.windowPrior = true;
  m.encoder.canonicalFrame = true;
  const ObservationEncoder encoder(m.encoder);
  m.network = priorOnly(encoder).online();
  saveModel(m, dir.file("p.model"));
  const Model back = loadModel(dir.file("p.model"));
  EXPECT_EQ(back.encoder, m.encoder);
  EXPECT_EQ(back.network.inputSkip(), m.encoder.priorOffset());
  // Without the prior the network has no residual input.
  Model plain;
  std::mt19937_64 rng(3);
  plain.network = Mlp({plain.encoder.size(), 8, kActions}, rng);
  saveModel(plain, dir.file("q.model"));
  EXPECT_EQ(loadModel(dir.file("q.model")).network.inputSkip(), -1);
  // A residual input that does not fit is refused.
  Mlp small({4, 4, kActions}, rng);
  EXPECT_THROW(small.setInputSkip(0), std::invalid_argument);
}
