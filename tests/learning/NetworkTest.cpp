#include <gtest/gtest.h>

#include <cmath>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Mlp.h"

using namespace ompl_dqn::learning;
using MatD = Eigen::MatrixXd;
using VecD = Eigen::VectorXd;

namespace {

// Loss of the double network on a batch for the TD loss with fixed targets.
double lossOf(MlpT<double>& net, const MatD& x, const std::vector<int>& actions, const VecD& y, TdLoss kind) {
  MatD g;
  return tdLoss<double>(net.forward(x), actions, y, kind, g);
}

// A loss's analytic gradient (what \p loss adds into its gradient argument) against central differences.
template <typename Loss>
void expectCentralDifferences(MatD q, const Loss& loss) {
  MatD grad = MatD::Zero(q.rows(), q.cols()), unused = grad;
  loss(q, grad);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const double keep = q.data()[i], e = 1e-7;
    q.data()[i] = keep + e;
    const double up = loss(q, unused);
    q.data()[i] = keep - e;
    const double down = loss(q, unused);
    q.data()[i] = keep;
    EXPECT_NEAR((up - down) / (2 * e), grad.data()[i], 1e-6) << "entry " << i;
  }
}
}  // namespace

namespace {

// The network's parameter gradients (backward() after a TD loss) against central differences of the loss.
void expectNetworkGradientsMatchCentralDifferences(MlpT<double>& net, const MatD& x,
                                                   const std::vector<int>& actions, const VecD& y) {
  for (TdLoss kind : {TdLoss::Squared, TdLoss::Huber}) {
    MatD gq;
    const MatD& q = net.forward(x);
    tdLoss<double>(q, actions, y, kind, gq);
    MlpT<double>::Gradients grads;
    net.backward(gq, grads);
    const double h = 1e-6;
    double worst = 0.0;
    for (std::size_t k = 0; k < net.layers().size(); ++k) {
      auto& layer = net.layers()[k];
      for (Eigen::Index i = 0; i < layer.w.size(); ++i) {
        const double keep = layer.w.data()[i];
        layer.w.data()[i] = keep + h;
        const double up = lossOf(net, x, actions, y, kind);
        layer.w.data()[i] = keep - h;
        const double down = lossOf(net, x, actions, y, kind);
        layer.w.data()[i] = keep;
        worst = std::max(worst, std::abs((up - down) / (2 * h) - grads[k].w.data()[i]));
      }
      for (Eigen::Index i = 0; i < layer.b.size(); ++i) {
        const double keep = layer.b(i);
        layer.b(i) = keep + h;
        const double up = lossOf(net, x, actions, y, kind);
        layer.b(i) = keep - h;
        const double down = lossOf(net, x, actions, y, kind);
        layer.b(i) = keep;
        worst = std::max(worst, std::abs((up - down) / (2 * h) - grads[k].b(i)));
      }
    }
    EXPECT_LT(worst, 1e-7) << (kind == TdLoss::Huber ? "huber" : "squared");
  }
}

}  // namespace

TEST(Mlp, GradientsMatchCentralDifferencesInDoublePrecision) {
  std::mt19937_64 rng(5);
  MlpT<double> net = Mlp({6, 7, 5, 8}, rng).cast<double>();
  MatD x = MatD::Random(6, 4);
  VecD y(4);
  y << 0.5, -2.0, 3.0, 0.1;  // large errors reach the Huber's linear part
  expectNetworkGradientsMatchCentralDifferences(net, x, {0, 3, 7, 3}, y);
}

namespace {

// A 2-2-3 dueling network: hidden h = ReLU(W0 x + b0), last layer (V, A1, A2, A3) = W1 h + b1.
MlpT<double> tinyDueling() {
  DenseLayerT<double> hidden{MatD(2, 2), VecD(2)}, head{MatD(4, 2), VecD(4)};
  hidden.w << 1.0, -1.0, 0.5, 2.0;
  hidden.b << 0.0, -1.0;
  head.w << 1.0, 1.0,  // V
      2.0, 0.0,        // A1
      0.0, 1.0,        // A2
      1.0, -1.0;       // A3
  head.b << 0.5, 0.0, -1.0, 0.0;
  MlpT<double> net({hidden, head});
  net.setDueling(true);
  return net;
}

}  // namespace

TEST(DuelingHead, HandComputedOutputsOfATinyNetwork) {
  MlpT<double> net = tinyDueling();
  EXPECT_TRUE(net.dueling());
  EXPECT_EQ(net.outputSize(), 3);  // the actions, not the head's 4 rows
  EXPECT_EQ(net.sizes(), (std::vector<int>{2, 2, 4}));
  MatD x(2, 2);
  x << 2.0, -1.0,  //
      1.0, 1.0;
  // Column 0: h = ReLU(2 - 1, 1 + 2 - 1) = (1, 2); V = 3.5, A = (2, 1, -1), mean 2/3: Q = 3.5 + A - 2/3.
  // Column 1: h = ReLU(-2, -0.5 + 2 - 1) = (0, 0.5); V = 1, A = (0, -0.5, -0.5), mean -1/3: Q = 1 + A + 1/3.
  MatD expected(3, 2);
  expected << 29.0 / 6, 4.0 / 3,  //
      23.0 / 6, 5.0 / 6,          //
      11.0 / 6, 5.0 / 6;
  const MatD forward = net.forward(x), predicted = net.predict(x);
  EXPECT_LT((forward - expected).cwiseAbs().maxCoeff(), 1e-12) << forward;
  EXPECT_LT((predicted - expected).cwiseAbs().maxCoeff(), 1e-12) << predicted;
  // Without the head the same weights give the raw (V, A) rows.
  net.setDueling(false);
  MatD raw(4, 2);
  raw << 3.5, 1.0,  //
      2.0, 0.0,     //
      1.0, -0.5,    //
      -1.0, -0.5;
  EXPECT_LT((net.predict(x) - raw).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DuelingHead, TheResidualInputIsAddedAfterTheAggregation) {
  // The tiny network with three more inputs, unused by the layers and added to the outputs.
  MlpT<double> tiny = tinyDueling();
  auto layers = tiny.layers();
  MatD w = MatD::Zero(2, 5);
  w.leftCols(2) = layers[0].w;
  layers[0].w = w;
  MlpT<double> net(layers);
  net.setDueling(true);
  net.setInputSkip(2);
  MatD x(5, 1);
  x << 2.0, 1.0, 0.25, 0.0, -1.0;
  VecD expected(3);
  expected << 29.0 / 6 + 0.25, 23.0 / 6, 11.0 / 6 - 1.0;
  EXPECT_LT((net.predict(x) - expected).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((net.forward(x) - expected).cwiseAbs().maxCoeff(), 1e-12);
  // The head reads 1 + outputSize() rows: a head on one row, or one whose outputs outgrow the skip, is
  // refused.
  MlpT<double> one({DenseLayerT<double>{MatD::Zero(1, 2), VecD::Zero(1)}});
  EXPECT_THROW(one.setDueling(true), std::invalid_argument);
  MlpT<double> fits({DenseLayerT<double>{MatD::Zero(4, 5), VecD::Zero(4)}});
  fits.setDueling(true);
  fits.setInputSkip(2);  // 3 outputs from input 2 on fit 5 inputs; 4 would not
  EXPECT_THROW(fits.setDueling(false), std::invalid_argument);
  EXPECT_TRUE(fits.dueling());
}

TEST(DuelingHead, TheAdvantagesAreCentredSoTheOutputsMeanIsTheValue) {
  std::mt19937_64 rng(8);
  MlpT<double> net = Mlp({6, 10, 9}, rng).cast<double>();
  net.setDueling(true);
  const MatD x = MatD::Random(6, 7);
  const MatD q = net.predict(x);
  ASSERT_EQ(q.rows(), 8);
  MlpT<double> raw = net;
  raw.setDueling(false);
  const MatD v = raw.predict(x).row(0);
  for (Eigen::Index j = 0; j < x.cols(); ++j)
    EXPECT_NEAR((q.col(j).array() - v(0, j)).sum(), 0.0, 1e-12) << "column " << j;
  // The value stream shifts every action alike: the greedy action is the advantages' argmax.
  MlpT<double> shifted = net;
  shifted.layers().back().b(0) += 3.0;
  EXPECT_LT((shifted.predict(x) - q - MatD::Constant(8, 7, 3.0)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DuelingHead, TheAggregationsTransposeIsTheGradientOfTheHeadsRows) {
  // One layer with zero weights: its biases are the head's rows (V, A), so backward()'s bias gradient is
  // dL/d(V, A), the aggregation's transpose applied to dL/dQ, here of L = |Q - t|^2 / 2.
  MlpT<double> net({DenseLayerT<double>{MatD::Zero(9, 3), VecD::Zero(9)}});
  net.setDueling(true);
  const MatD x = MatD::Random(3, 1);
  VecD t(8);
  t << 0.5, -1.0, 2.0, 0.0, 0.25, -0.75, 1.5, 3.0;
  MatD head(9, 1);
  head << 0.3, -1.2, 0.7, 2.0, -0.4, 0.0, 1.1, -2.2, 0.9;
  expectCentralDifferences(head, [&](const MatD& rows, MatD& grad) {
    net.layers()[0].b = rows.col(0);
    const MatD d = net.forward(x) - t;
    MlpT<double>::Gradients g;
    net.backward(d, g);
    grad.col(0) += g[0].b;
    return 0.5 * d.squaredNorm();
  });
}

TEST(DuelingHead, GradientsMatchCentralDifferencesInDoublePrecision) {
  std::mt19937_64 rng(6);
  MlpT<double> net = Mlp({12, 7, 5, 9}, rng).cast<double>();
  net.setDueling(true);
  net.setInputSkip(4);
  MatD x = MatD::Random(12, 4);
  VecD y(4);
  y << 0.5, -2.0, 3.0, 0.1;
  expectNetworkGradientsMatchCentralDifferences(net, x, {0, 3, 7, 3}, y);
  const MlpT<float> back = net.cast<float>();  // cast keeps the head and the skip
  EXPECT_TRUE(back.dueling());
  EXPECT_EQ(back.inputSkip(), 4);
  EXPECT_EQ(back.outputSize(), 8);
}

TEST(TdLoss, GradientWithRespectToQMatchesCentralDifferences) {
  MatD q = MatD::Random(8, 5);
  const std::vector<int> a{1, 1, 4, 0, 7};
  VecD y(5);
  y << 0.2, 5.0, -4.0, 0.0, 0.3;
  for (TdLoss kind : {TdLoss::Squared, TdLoss::Huber}) {
    MatD g, unused;
    tdLoss<double>(q, a, y, kind, g);
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      const double keep = q.data()[i], h = 1e-6;
      q.data()[i] = keep + h;
      const double up = tdLoss<double>(q, a, y, kind, unused);
      q.data()[i] = keep - h;
      const double down = tdLoss<double>(q, a, y, kind, unused);
      q.data()[i] = keep;
      EXPECT_NEAR((up - down) / (2 * h), g.data()[i], 1e-8);
    }
  }
  // Squared loss by hand: d = q - y; loss = mean(d^2 / 2).
  MatD q1 = MatD::Zero(8, 2);
  q1(2, 0) = 1.0;
  q1(5, 1) = -1.0;
  VecD y1(2);
  y1 << 3.0, 1.0;
  MatD g1;
  EXPECT_DOUBLE_EQ(tdLoss<double>(q1, {2, 5}, y1, TdLoss::Squared, g1), (4.0 / 2 + 4.0 / 2) / 2);
  EXPECT_DOUBLE_EQ(g1(2, 0), -1.0);
  EXPECT_DOUBLE_EQ(g1(5, 1), -1.0);
  EXPECT_DOUBLE_EQ(tdLoss<double>(q1, {2, 5}, y1, TdLoss::Huber, g1), (1.5 + 1.5) / 2);
}

TEST(TdTargets, TerminalTruncatedAndDoubleDqnByHand) {
  // Three transitions: terminal (discount 0), bootstrapping with gamma = 0.9 (a truncated step still
  // bootstraps), and one where the online and target networks disagree on the best next action.
  VecD r(3), disc(3);
  r << 1.0, -0.25, 0.5;
  disc << 0.0, 0.9, 0.9;
  MatD qT = MatD::Zero(8, 3), qO = MatD::Zero(8, 3);
  qT(3, 0) = 100.0;  // ignored: terminal
  qT(2, 1) = 2.0;    // max of the target net
  qT(6, 1) = 1.0;
  qT(6, 2) = 4.0;  // target's favourite
  qT(1, 2) = 3.0;
  qO(2, 1) = 0.5;  // online agrees on column 1
  qO(1, 2) = 9.0;  // online prefers action 1 in column 2
  const VecD plain = tdTargets<double>(r, disc, qT, nullptr);
  EXPECT_DOUBLE_EQ(plain(0), 1.0);
  EXPECT_DOUBLE_EQ(plain(1), -0.25 + 0.9 * 2.0);
  EXPECT_DOUBLE_EQ(plain(2), 0.5 + 0.9 * 4.0);
  const VecD dbl = tdTargets<double>(r, disc, qT, &qO);
  EXPECT_DOUBLE_EQ(dbl(0), 1.0);
  EXPECT_DOUBLE_EQ(dbl(1), -0.25 + 0.9 * 2.0);
  EXPECT_DOUBLE_EQ(dbl(2), 0.5 + 0.9 * 3.0);  // target's value of the online net's choice
}

TEST(AdvantageLearning, LowersTargetsOfNonGreedyActionsByAlphaTimesTheGap) {
  // Bellemare et al. (2016): y -= alpha (max_b Q(s, b) - Q(s, a)). The greedy action's target is unchanged.
  VecD y(3);
  y << 1.0, 0.5, -0.2;
  MatD qs = MatD::Zero(8, 3);
  qs(4, 0) = 0.8;  // column 0: action 4 is greedy and taken
  qs(2, 1) = 0.6;  // column 1: greedy 2 (0.6), taken 5 (0.1): gap 0.5
  qs(5, 1) = 0.1;
  qs(0, 2) = -0.3;  // column 2: all others 0, so greedy is any zero; taken 0: gap 0.3
  advantageLearningCorrection<double>(y, qs, {4, 5, 0}, 0.9);
  EXPECT_DOUBLE_EQ(y(0), 1.0);
  EXPECT_DOUBLE_EQ(y(1), 0.5 - 0.9 * 0.5);
  EXPECT_DOUBLE_EQ(y(2), -0.2 - 0.9 * 0.3);
}

TEST(Adam, FirstStepMovesEachWeightByTheLearningRate) {
  std::mt19937_64 rng(1);
  Mlp net({3, 2}, rng);
  const Mlp before = net;
  AdamConfig c;
  c.learningRate = 0.01;
  Adam adam(net, c);
  Gradients g = net.zeroGradients();
  g[0].w.setConstant(0.3f);
  g[0].w(1, 2) = -2.0f;
  adam.step(net, g);
  // Bias-corrected first step: -lr * sign(g) (up to epsilon).
  EXPECT_NEAR(net.layers()[0].w(0, 0) - before.layers()[0].w(0, 0), -0.01, 1e-6);
  EXPECT_NEAR(net.layers()[0].w(1, 2) - before.layers()[0].w(1, 2), 0.01, 1e-6);
  EXPECT_EQ(net.layers()[0].b, before.layers()[0].b);  // zero gradient, no move
  EXPECT_THROW(Adam(net, AdamConfig{-1.0}), std::invalid_argument);
}

TEST(GradientClip, ScalesToTheLimit) {
  std::mt19937_64 rng(1);
  Mlp net({2, 2}, rng);
  Gradients g = net.zeroGradients();
  g[0].w << 3.0f, 0.0f, 0.0f, 4.0f;
  EXPECT_NEAR(clipGradientNorm(g, 1.0), 5.0, 1e-6);
  EXPECT_NEAR(g[0].w(0, 0), 0.6f, 1e-6);
  EXPECT_NEAR(g[0].w(1, 1), 0.8f, 1e-6);
}

TEST(DqnAgent, SameSeedSameWeightsDifferentSeedDifferentWeights) {
  const auto run = [](std::uint64_t seed, bool dueling = false) {
    std::mt19937_64 rng(seed);
    AgentConfig c;
    c.hidden = {16, 16};
    c.dueling = dueling;
    c.targetSync = 7;
    DqnAgent agent(10, c, rng);
    TransitionStore store(100, 10);
    std::vector<float> o(10), o2(10);
    for (int i = 0; i < 100; ++i) {
      for (auto& v : o) v = static_cast<float>(rng() % 100) / 100.0f;
      for (auto& v : o2) v = static_cast<float>(rng() % 100) / 100.0f;
      store.push({o.data(), o2.data(), static_cast<int>(rng() % 8), static_cast<float>(rng() % 3) - 1.0f,
                  (i % 5) ? 0.9f : 0.0f, 0});
    }
    UniformReplay replay;
    std::vector<std::size_t> batch;
    for (int k = 0; k < 50; ++k) {
      replay.sample(store, 16, rng, batch);
      agent.update(store, batch);
    }
    return agent.online();
  };
  const Mlp a = run(11), b = run(11), c = run(12);
  for (std::size_t k = 0; k < a.layers().size(); ++k) {
    EXPECT_TRUE((a.layers()[k].w.array() == b.layers()[k].w.array()).all());
    EXPECT_TRUE((a.layers()[k].b.array() == b.layers()[k].b.array()).all());
  }
  EXPECT_FALSE((a.layers()[0].w.array() == c.layers()[0].w.array()).all());
  // The dueling head trains as deterministically, and its updates move both streams.
  const Mlp d = run(11, true), e = run(11, true);
  ASSERT_TRUE(d.dueling());
  for (std::size_t k = 0; k < d.layers().size(); ++k) {
    EXPECT_TRUE((d.layers()[k].w.array() == e.layers()[k].w.array()).all());
    EXPECT_TRUE((d.layers()[k].b.array() == e.layers()[k].b.array()).all());
  }
  EXPECT_NE(d.layers().back().b(0), 0.0f);                        // the value's bias (zero at the start)
  EXPECT_GT(d.layers().back().b.tail(8).cwiseAbs().sum(), 0.0f);  // the advantages'
}

TEST(DqnAgent, GreedyActionIsTheArgmaxOfTheBatchForward) {
  // The rollout's single-sample pass (qValues) against the batch pass, plain and dueling, with and without
  // the residual input.
  for (const bool dueling : {false, true})
    for (const int skip : {-1, 12}) {
      std::mt19937_64 rng(2);
      AgentConfig config;
      config.dueling = dueling;
      DqnAgent agent(20, config, rng, skip);
      ASSERT_EQ(agent.online().dueling(), dueling);
      ASSERT_EQ(agent.online().layers().back().w.rows(), dueling ? 9 : 8);
      ASSERT_EQ(agent.online().outputSize(), 8);
      Matrix x = Matrix::Random(20, 30);
      const Matrix q = agent.online().predict(x);
      for (int j = 0; j < 30; ++j) {
        Eigen::Index best;
        q.col(j).maxCoeff(&best);
        EXPECT_EQ(agent.greedyAction(x.col(j).data()), best);
        float single[8];
        agent.qValues(x.col(j).data(), single);
        for (int a = 0; a < 8; ++a) EXPECT_NEAR(single[a], q(a, j), 1e-5) << dueling << " " << skip;
      }
    }
}

TEST(LargeMarginLoss, HandComputedValuesAndGradients) {
  // Three columns, margin 0.8, weight 2: (a) one optimal action 0 scoring below action 1, (b) two optimal
  // actions {0, 1} with 1 ahead of every other by more than the margin, (c) no label.
  MatD q = MatD::Zero(8, 3);
  q(0, 0) = 1.0, q(1, 0) = 2.0, q(2, 0) = 0.5;
  q(0, 1) = 1.0, q(1, 1) = 2.0, q(2, 1) = 0.5;
  q(3, 2) = 9.0;
  const std::vector<std::uint8_t> optimal{0b1, 0b11, 0};
  MatD g = MatD::Zero(8, 3);
  // (a) max_a q + l = q(1) + 0.8 = 2.8; minus q(0) = 1: 1.8. (b) max is q(1) + 0 = 2 (q(2) + 0.8 = 1.3), the
  // expert q(1) = 2: 0. (c) 0. Mean over the 3 columns: 0.6.
  EXPECT_DOUBLE_EQ(largeMarginLoss<double>(q, optimal, 0.8, 2.0, g), 1.8 / 3);
  EXPECT_DOUBLE_EQ(g(1, 0), 2.0 / 3);
  EXPECT_DOUBLE_EQ(g(0, 0), -2.0 / 3);
  EXPECT_EQ((g.col(1).array() != 0).count(), 0);  // satisfied: the max and the expert are one action
  EXPECT_EQ((g.col(2).array() != 0).count(), 0);  // unlabelled
  // It adds to the TD gradient already there.
  MatD h = MatD::Constant(8, 3, 1.0);
  largeMarginLoss<double>(q, optimal, 0.8, 2.0, h);
  EXPECT_DOUBLE_EQ(h(1, 0), 1.0 + 2.0 / 3);
  // Where it is differentiable it matches central differences (weight 1).
  const std::vector<std::uint8_t> sets{0b10010, 0b1, 0b10000000, 0b1100};
  expectCentralDifferences(MatD::Random(8, 4), [&](const MatD& x, MatD& gx) {
    return largeMarginLoss<double>(x, sets, 0.3, 1.0, gx);
  });
}

TEST(DqnAgent, TheMarginLossMovesTheGreedyActionToTheLabel) {
  // One labelled transition, repeated: with only the margin loss acting (reward 0, terminal, so the TD
  // target is 0 for the taken action), the greedy action becomes the labelled one.
  std::mt19937_64 rng(3);
  AgentConfig c;
  c.hidden = {16};
  c.marginWeight = 1.0;
  DqnAgent agent(4, c, rng);
  TransitionStore store(8, 4);
  const float obs[4] = {0.5f, -1.0f, 0.25f, 1.0f};
  for (int i = 0; i < 8; ++i) store.push({obs, obs, 2, 0.0f, 0.0f, 0, 1u << 6});
  const std::vector<std::size_t> batch{0, 1, 2, 3, 4, 5, 6, 7};
  UpdateStats u;
  for (int k = 0; k < 300; ++k) u = agent.update(store, batch);
  EXPECT_EQ(agent.greedyAction(obs), 6);
  EXPECT_LT(u.marginLoss, 1e-3);
  float q[kActions];
  agent.qValues(obs, q);
  for (int a = 0; a < kActions; ++a) {
    if (a != 6) {
      EXPECT_GE(q[6] - q[a], 0.8f - 1e-3f) << "action " << a;
    }
  }
}

TEST(RegretLoss, HandComputedValuesAndGradients) {
  // Two columns, weight 2: (a) optimal {0, 1} with q(1) > q(0), so e = 1; regrets 0 for 0 and 1, 1 for the
  // rest; q(2) = 0.5 below q(1) = 2 by 1.5 where the regret says 1: d = 0.5, the others (q = 0) d = -1.
  // (b) no label (NaN regrets): 0.
  MatD q = MatD::Zero(8, 2);
  q(0, 0) = 1.0, q(1, 0) = 2.0, q(2, 0) = 0.5;
  MatD rho = MatD::Constant(8, 2, 1.0);
  rho(0, 0) = rho(1, 0) = 0.0;
  rho.col(1).setConstant(std::nan(""));
  const std::vector<std::uint8_t> optimal{0b11, 0b1};
  MatD g = MatD::Zero(8, 2);
  // d: action 0: 1 - 2 + 0 = -1; action 2: 0.5 - 2 + 1 = -0.5; actions 3..7: 0 - 2 + 1 = -1.
  // J = (1 + 0.25 + 5) / 2 / 7 per column, mean over the 2 columns.
  EXPECT_DOUBLE_EQ(regretLoss<double>(q, rho, optimal, 2.0, g), 6.25 / 14 / 2);
  EXPECT_DOUBLE_EQ(g(0, 0), 2.0 * -1.0 / 14);
  EXPECT_DOUBLE_EQ(g(2, 0), 2.0 * -0.5 / 14);
  EXPECT_DOUBLE_EQ(g(1, 0), 2.0 * 6.5 / 14);  // minus the sum of the others' d
  EXPECT_EQ((g.col(1).array() != 0).count(), 0);
  // Central differences (weight 1) on random scores and regrets.
  MatD q2 = MatD::Random(8, 3), rho2 = MatD::Random(8, 3).cwiseAbs() * 4.0;
  const std::vector<std::uint8_t> sets{0b100, 0b1000001, 0b10000000};
  for (int j = 0; j < 3; ++j)
    for (int a = 0; a < 8; ++a)
      if ((sets[j] >> a) & 1u) rho2(a, j) = 0.0;
  expectCentralDifferences(
      q2, [&](const MatD& x, MatD& gx) { return regretLoss<double>(x, rho2, sets, 1.0, gx); });
}

TEST(CorrectionShrinkage, HandComputedValuesAndGradients) {
  // One column of 8 scores over a prior held by inputs 2..9 of 10: q = prior + c with c = (4, 0, ..., 0),
  // mean 0.5, centred (3.5, -0.5 x 7): J = (12.25 + 7 x 0.25) / 8 / 2 = 0.875; the gradient, weight 2, is 2 x
  // the centred correction / 8. A constant added to every score changes nothing.
  MatD x = MatD::Random(10, 1), q(8, 1);
  for (int a = 0; a < 8; ++a) q(a, 0) = x(2 + a, 0) + (a == 0 ? 4.0 : 0.0);
  MatD g = MatD::Zero(8, 1);
  EXPECT_DOUBLE_EQ(correctionShrinkage<double>(q, x, 2, 2.0, g), 0.875);
  EXPECT_NEAR(g(0, 0), 2.0 * 3.5 / 8, 1e-12);
  for (int a = 1; a < 8; ++a) EXPECT_NEAR(g(a, 0), 2.0 * -0.5 / 8, 1e-12);
  MatD shifted = q.array() + 3.0, g2 = MatD::Zero(8, 1);
  EXPECT_NEAR(correctionShrinkage<double>(shifted, x, 2, 2.0, g2), 0.875, 1e-12);
  // Central differences on random scores, three columns.
  const MatD x3 = MatD::Random(12, 3), q3 = MatD::Random(8, 3);
  expectCentralDifferences(
      q3, [&](const MatD& v, MatD& gv) { return correctionShrinkage<double>(v, x3, 4, 1.0, gv); });
}

TEST(DqnAgent, TheRegretLossMakesScoreGapsTheRegrets) {
  // One labelled transition, repeated, only the regret loss acting: the scores' gaps to the optimal move
  // become the regrets, and the optimal move becomes the greedy one.
  std::mt19937_64 rng(3);
  AgentConfig c;
  c.hidden = {16};
  c.regretWeight = 1.0;
  DqnAgent agent(4, c, rng);
  TransitionStore store(8, 4);
  const float obs[4] = {0.5f, -1.0f, 0.25f, 1.0f};
  const float regret[8] = {1.0f, 2.0f, 0.5f, 3.0f, 8.0f, 0.0f, 1.5f, 0.25f};
  for (int i = 0; i < 8; ++i) store.push({obs, obs, 2, 0.0f, 0.0f, 0, 1u << 5, regret});
  const std::vector<std::size_t> batch{0, 1, 2, 3, 4, 5, 6, 7};
  for (int k = 0; k < 2000; ++k) agent.update(store, batch);
  EXPECT_EQ(agent.greedyAction(obs), 5);
  float q[kActions];
  agent.qValues(obs, q);
  for (int a = 0; a < kActions; ++a) EXPECT_NEAR(q[5] - q[a], regret[a], 0.05) << "action " << a;
}
