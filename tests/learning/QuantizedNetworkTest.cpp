// The int8 forward pass (QuantizedNetwork, Policy's Precision::Int8) against the fp32 reference: exact values
// where int8 rounding is exact, bit-equal kernels, and the shipped model's actions on recorded observations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/learning/QuantizedNetwork.h"
#include "ompl_dqn/maps/MapFamilies.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

DenseLayer layer(int rows, int cols, std::initializer_list<float> w, std::initializer_list<float> b) {
  DenseLayer l;
  l.w.resize(rows, cols);
  auto it = w.begin();
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) l.w(i, j) = *it++;
  l.b = Vector(rows);
  std::copy(b.begin(), b.end(), l.b.data());
  return l;
}

std::vector<float> fp32Outputs(const Mlp& net, const std::vector<float>& x) {
  std::vector<float> out(static_cast<std::size_t>(net.outputSize()));
  std::vector<Matrix> layers;
  Matrix last;
  net.predictSample(x.data(), out.data(), layers, last);
  return out;
}

std::vector<float> int8Outputs(const QuantizedNetwork& net, const std::vector<float>& x) {
  std::vector<float> out(static_cast<std::size_t>(net.outputSize()));
  net.predictSample(x.data(), out.data());
  return out;
}

}  // namespace

// Every row's largest |weight| is 127 (row scale 1) and every quantized vector's largest |value| is 127
// times a power of two (scale 1 or 128) with its values multiples of that power: int8 rounding is exact, so
// the int8 pass gives the fp32 values exactly.
TEST(QuantizedNetwork, HandComputedValuesWhereRoundingIsExact) {
  // x = (127, 1, -3): h1 = ReLU(127 * 127 + 2 * -3 + 133, 64 * 127 + 127 - 3 - 60) = (16256, 8192), on the
  // scale 128: (127, 64). h2 = 128 * (127 * 127 - 127 * 64, -127 + 127 * 64) + (0.5, -0.25)
  // = (1024128.5, 1024127.75). Out = (h2_0 - h2_1, 0.5 h2_0 + 1) = (0.75, 512065.25).
  const Mlp net({layer(2, 3, {127, 0, 2, 64, 127, 1}, {133, -60}),
                 layer(2, 2, {127, -127, -1, 127}, {0.5f, -0.25f}), layer(2, 2, {1, -1, 0.5f, 0}, {0, 1})});
  const std::vector<float> x{127, 1, -3};
  const QuantizedNetwork q(net);
  EXPECT_EQ(int8Outputs(q, x), (std::vector<float>{0.75f, 512065.25f}));
  EXPECT_EQ(fp32Outputs(net, x), (std::vector<float>{0.75f, 512065.25f}));
}

TEST(QuantizedNetwork, HandComputedDuelingHeadAndResidualInput) {
  // Residual input x[2, 4) (its own quantization segment: (127, -127), scale 1, as x[0, 2)).
  // h = ReLU(127 * 127 - 127 - 2 * 127, 127 * 127 + 3 * 127) = (15748, 16510); the fp32 head: V = 15748,
  // A = (16510, 16129), mean 16319.5; Q = A + V - mean + x[2, 4) = (16065.5, 15430.5).
  Mlp net(
      {layer(2, 4, {127, 1, 0, 2, 0, -127, 3, 0}, {0, 0}), layer(3, 2, {1, 0, 0, 1, 0.5f, 0.5f}, {0, 0, 0})});
  net.setDueling(true);
  net.setInputSkip(2);
  const std::vector<float> x{127, -127, 127, -127};
  EXPECT_EQ(int8Outputs(QuantizedNetwork(net), x), (std::vector<float>{16065.5f, 15430.5f}));
  EXPECT_EQ(fp32Outputs(net, x), (std::vector<float>{16065.5f, 15430.5f}));
}

TEST(QuantizedNetwork, AnAllZeroInputGivesTheBiasesPath) {
  // Zero input: scale 0, every sum 0; h = ReLU(b1) = (2, 0); out = 3 * 2 - 1 = 5.
  const Mlp net({layer(2, 2, {1, 2, 3, 4}, {2, -1}), layer(1, 2, {3, 7}, {-1})});
  EXPECT_EQ(int8Outputs(QuantizedNetwork(net), {0, 0}), (std::vector<float>{5.0f}));
}

TEST(QuantizedNetwork, ThePortableAndTheAvx2KernelsAgreeBitForBit) {
  if (!QuantizedNetwork::kernelAvailable(QuantizedNetwork::Kernel::Avx2)) GTEST_SKIP() << "no AVX2 here";
  std::mt19937_64 rng(11);
  // The default shape with sizes that are not multiples of the blocks, the dueling head and the residual
  // input (three input segments).
  Mlp net({173, 127, 61, 9}, rng);
  std::uniform_real_distribution<float> bias(-1.0f, 1.0f);
  for (auto& l : net.layers())
    for (Eigen::Index i = 0; i < l.b.size(); ++i) l.b(i) = bias(rng);
  net.setDueling(true);
  net.setInputSkip(165);
  QuantizedNetwork portable(net), avx2(net);
  portable.setKernel(QuantizedNetwork::Kernel::Portable);
  avx2.setKernel(QuantizedNetwork::Kernel::Avx2);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int t = 0; t < 50; ++t) {
    std::vector<float> x(173);
    for (float& v : x) v = u(rng) * (t % 3 == 0 ? 8.0f : 1.0f);
    if (t % 5 == 0) std::fill(x.begin() + 165, x.end(), 0.0f);  // an all-zero segment
    EXPECT_EQ(int8Outputs(portable, x), int8Outputs(avx2, x)) << "input " << t;
  }
}

namespace {
// The observations \p policy encodes when rolled out (fp32, the planner's safeguards) on \p worlds, one
// after the other, ObservationEncoder::size() floats each.
std::vector<float> recordedObservations(const Policy& policy, const std::vector<maps::RandomWorld>& worlds) {
  std::vector<float> observations, obs(static_cast<std::size_t>(policy.encoder().size()));
  const ActionScorer recorder = [&](const maps::OccupancyGrid& g, maps::Cell a, maps::Cell t,
                                    const std::vector<std::uint16_t>& v, float s[kActions]) {
    policy.encoder().encode(g, a, t, v, obs.data());
    observations.insert(observations.end(), obs.begin(), obs.end());
    policy.scores(g, a, t, v, s);
  };
  RolloutOptions options = plannerSafeguards();
  options.tieFrame = policy.tieFrame();
  for (const maps::RandomWorld& w : worlds) rollout(w.grid, w.start, w.goal, recorder, options);
  return observations;
}
}  // namespace

TEST(Policy, PrecisionIsSelectableAndNamed) {
  EXPECT_EQ(parsePrecision("int8"), Precision::Int8);
  EXPECT_EQ(parsePrecision("float32"), Precision::Float32);
  EXPECT_THROW(parsePrecision("fp16"), std::invalid_argument);
  EXPECT_STREQ(precisionName(Precision::Int8), "int8");
  Policy p = Policy::load(OMPL_DQN_SHIPPED_MODEL);
  EXPECT_EQ(p.precision(), Precision::Float32);  // the default: int8 is an opt-in
  p.setPrecision(Precision::Int8);
  EXPECT_EQ(p.precision(), Precision::Int8);
}

// The shipped model rolled out (fp32, the planner's safeguards) on seeded paper worlds and generated family
// maps; at the recorded observations the int8 pass's greedy action is the fp32 one on at least 95 % of them
// (measured on the shipped model: 96.00 % of 10675, printed; 96.07 %, 96.11 %, 96.35 % and 97.87 % on the
// four before it), the largest Q-value error of an observation has a median below 1 and a maximum below 10
// (measured 0.56 and 2.89; 0.21 and 1.73, 0.20 and 1.56, 0.11 and 5.8 on the models before: the network's
// per-row weight rounding alone gives the same, its activations cancel large terms; the 15000-episode
// model's larger weights round coarser), and the
// success of the two precisions on the same 200 worlds differs by at most one world (0.5 points).
TEST(Policy, Int8ChoosesTheFp32ActionOnRecordedObservationsOfTheShippedModel) {
  const Policy fp32 = Policy::load(OMPL_DQN_SHIPPED_MODEL, Precision::Float32);
  const Policy int8 = Policy::load(OMPL_DQN_SHIPPED_MODEL, Precision::Int8);
  std::vector<maps::RandomWorld> worlds = protocolMaps(75, 100, 5);
  for (maps::MapFamily f : maps::allMapFamilies()) {
    const std::vector<maps::RandomWorld> family = familyTestQueries(f, 32, 20, 6);
    worlds.insert(worlds.end(), family.begin(), family.end());
  }
  const int n = fp32.encoder().size();
  const std::vector<float> observations = recordedObservations(fp32, worlds);
  const std::size_t count = observations.size() / static_cast<std::size_t>(n);
  ASSERT_GT(count, 2000u);
  std::size_t same = 0;
  std::vector<float> errors;  // max_a |q8 - q32| of each observation
  for (std::size_t k = 0; k < count; ++k) {
    float q32[kActions], q8[kActions];
    fp32.qValues(observations.data() + k * n, q32);
    int8.qValues(observations.data() + k * n, q8);
    same += std::max_element(q32, q32 + kActions) - q32 == std::max_element(q8, q8 + kActions) - q8;
    float e = 0.0f;
    for (int a = 0; a < kActions; ++a) e = std::max(e, std::abs(q32[a] - q8[a]));
    errors.push_back(e);
  }
  std::sort(errors.begin(), errors.end());
  const double agreement = static_cast<double>(same) / static_cast<double>(count);
  const float median = errors[errors.size() / 2], worst = errors.back();
  std::printf(
      "int8 vs fp32 on %zu recorded observations: argmax agrees on %.2f %%, max_a |q8 - q32| median %.4f, "
      "max %.4f\n",
      count, 100.0 * agreement, median, worst);
  EXPECT_GE(agreement, 0.95);
  EXPECT_LT(median, 1.0f);
  EXPECT_LT(worst, 10.0f);

  const std::vector<maps::RandomWorld> protocol = protocolMaps(75, 200, 7);
  const auto successes = [&](const Policy& p) {
    RolloutOptions o = plannerSafeguards();
    o.tieFrame = p.tieFrame();
    return evaluatePolicy(protocol, p.scorer(), o).successes;
  };
  EXPECT_LE(std::abs(successes(fp32) - successes(int8)), 1);
}

// The correction scale on the shipped model (which has the window prior): at recorded observations of its
// rollouts, scale 0 gives Q-values equal to the prior's inputs exactly (the last layer is all zero), scale
// 0.5 half the correction (within float rounding), and setting 1 again the model's own Q-values bit for bit;
// the int8 pass is rebuilt from the scaled layer. Scales outside [0, 4] are refused, and a model without the
// prior takes only 1.
TEST(Policy, TheCorrectionScaleScalesWhatTheNetworkAddsToItsWindowPrior) {
  Policy p = Policy::load(OMPL_DQN_SHIPPED_MODEL);
  const Policy trained = p;
  const int n = p.encoder().size(), prior = p.encoderConfig().priorOffset();
  ASSERT_GE(prior, 0);
  const std::vector<float> observations = recordedObservations(trained, protocolMaps(75, 20, 7));
  const std::size_t count = observations.size() / static_cast<std::size_t>(n);
  ASSERT_GT(count, 200u);
  EXPECT_EQ(p.correctionScale(), 1.0);
  Policy half = p, none = p, none8 = p;
  half.setCorrectionScale(0.5);
  none.setCorrectionScale(0.0);
  none8.setPrecision(Precision::Int8);
  none8.setCorrectionScale(0.0);
  p.setCorrectionScale(0.5);
  p.setCorrectionScale(1.0);
  std::size_t corrected = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const float* x = observations.data() + k * n;
    float q1[kActions], qh[kActions], q0[kActions], q08[kActions], qBack[kActions];
    trained.qValues(x, q1);
    half.qValues(x, qh);
    none.qValues(x, q0);
    none8.qValues(x, q08);
    p.qValues(x, qBack);
    for (int a = 0; a < kActions; ++a) {
      ASSERT_EQ(q0[a], x[prior + a]) << "observation " << k;
      ASSERT_NEAR(q08[a], x[prior + a], 1e-6) << "observation " << k;
      ASSERT_NEAR(qh[a] - x[prior + a], 0.5f * (q1[a] - x[prior + a]), 1e-4) << "observation " << k;
      ASSERT_EQ(qBack[a], q1[a]) << "observation " << k;
      corrected += std::abs(q1[a] - x[prior + a]) > 0.1f;
    }
  }
  EXPECT_GT(corrected, count);  // the network does correct its prior
  EXPECT_THROW(p.setCorrectionScale(4.5), std::invalid_argument);
  EXPECT_THROW(p.setCorrectionScale(-0.1), std::invalid_argument);
  EXPECT_THROW(p.setCorrectionScale(std::nan("")), std::invalid_argument);
  EXPECT_EQ(p.correctionScale(), 1.0);

  EncoderConfig plain;  // no window prior
  std::mt19937_64 rng(1);
  Mlp net({ObservationEncoder(plain).size(), 8, kActions}, rng);
  Policy noPrior(net, plain);
  EXPECT_THROW(noPrior.setCorrectionScale(0.5), std::invalid_argument);
  noPrior.setCorrectionScale(1.0);
}
