#pragma once
/// \file DqnAgent.h
/// \brief The DQN learner: online and target networks, Adam, TD loss, epsilon-greedy (Mnih et al., 2015),
/// with Double DQN (van Hasselt et al., 2016) as an option.

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/Replay.h"

namespace ompl_dqn::learning {

/// \brief The TD loss.
enum class TdLoss {
  Squared,  ///< (y - Q)^2 / 2, the paper's step 5 (up to the constant).
  Huber,    ///< Huber with threshold 1.
};

/// \brief Options of the learner.
struct AgentConfig {
  std::vector<int> hidden{128, 128};  ///< Hidden layer sizes.
  AdamConfig adam;                    ///< Optimiser.
  double gamma{0.97};                 ///< Discount.
  TdLoss loss{TdLoss::Huber};         ///< TD loss.
  double gradientClip{10.0};          ///< Global gradient-norm limit (0: none).
  int targetSync{2000};               ///< Updates between hard target syncs (the paper's M).
  bool doubleDqn{true};               ///< Select the next action with the online network.
  /// \brief A fresh agent's network ends in a dueling head (Mlp::setDueling; Wang et al., 2016): a value and
  /// 8 advantages, Q = V + A - mean(A). An agent around trained weights takes the network's own head.
  bool dueling{false};
  /// \brief Advantage learning (Bellemare et al., 2016, "Increasing the action gap"): the target of Q(s, a)
  /// is lowered by alpha (max_b Q_target(s, b) - Q_target(s, a)). It keeps the optimal policy and widens the
  /// gaps between actions, which reward (1) makes a few hundredths wide far from the goal (0: plain DQN).
  double advantageLearning{0.0};
  /// \brief Weight lambda of the large-margin loss towards the exact-cost labels (DQfD, Hester et al., 2018:
  /// J = J_TD + lambda J_E), on every labelled transition of the batch (0: off, plain DQN).
  double marginWeight{0.0};
  /// \brief The margin l of J_E: how far above every non-optimal action an optimal one must score.
  double margin{0.8};
  /// \brief Weight of the regret loss (regretLoss()): every action's score below the best optimal one's by
  /// its exact-cost regret, on every labelled transition (0: off).
  double regretWeight{0.0};
  /// \brief The exact-cost labels' visited-cell penalty (cells per visit of a move's target cell, as the
  /// window prior's search charges; 0: the labels ignore the visited cells).
  double labelVisitPenalty{0.0};
  /// \brief Weight of the correction shrinkage (correctionShrinkage(): the learned correction of the window
  /// prior pulled towards no preference between moves; 0: off; needs the window prior).
  double correctionShrinkage{0.0};
  /// \brief How far the exact-cost labels see the map, cells (Chebyshev) around the labelled cell, with free
  /// space assumed beyond (OptimalMoveLabels::reset); 0: the whole map.
  int labelHorizon{0};
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
};

/// \brief Epsilon-greedy schedule over environment steps.
struct EpsilonSchedule {
  double start{1.0};        ///< Epsilon at step 0.
  double end{0.05};         ///< Final epsilon.
  long decaySteps{20000};   ///< Steps over which it decays.
  bool exponential{false};  ///< Exponential instead of linear decay.
  /// \brief Probability that an exploratory move is drawn among the moves that do not collide (the agent sees
  /// its 3 x 3 neighbourhood) rather than among all 8. Q-learning is off-policy, so this changes only which
  /// transitions are collected; collisions of greedy moves are still taken and learned.
  double safeShare{1.0};
  /// \brief Epsilon after \p step environment steps.
  double value(long step) const;
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
};

/// \brief TD targets y_j = r_j + discount_j * Q_target(s'_j, a*_j) with a*_j = argmax_a Q_target(s'_j, a), or
/// argmax_a Q_online(s'_j, a) with Double DQN (\p qNextOnline non-null). discount_j is 0 for terminal s'_j.
template <typename S>
Eigen::Matrix<S, Eigen::Dynamic, 1> tdTargets(
    const Eigen::Matrix<S, Eigen::Dynamic, 1>& rewards, const Eigen::Matrix<S, Eigen::Dynamic, 1>& discounts,
    const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& qNextTarget,
    const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>* qNextOnline) {
  Eigen::Matrix<S, Eigen::Dynamic, 1> y(rewards.size());
  for (Eigen::Index j = 0; j < rewards.size(); ++j) {
    Eigen::Index a;
    if (qNextOnline)
      qNextOnline->col(j).maxCoeff(&a);
    else
      qNextTarget.col(j).maxCoeff(&a);
    y(j) = rewards(j) + discounts(j) * qNextTarget(a, j);
  }
  return y;
}

/// \brief Advantage learning's correction, in place: y_j -= alpha (max_b qState(b, j) - qState(actions_j,
/// j)), where qState holds the target network's Q-values of the states s_j themselves.
template <typename S>
void advantageLearningCorrection(Eigen::Matrix<S, Eigen::Dynamic, 1>& y,
                                 const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& qState,
                                 const std::vector<int>& actions, S alpha) {
  for (Eigen::Index j = 0; j < y.size(); ++j)
    y(j) -= alpha * (qState.col(j).maxCoeff() - qState(actions[static_cast<std::size_t>(j)], j));
}

/// \brief Mean TD loss over the batch of Q(s_j, a_j) = q(actions_j, j) against \p targets, and its gradient
/// with respect to q (zero but at the taken actions).
template <typename S>
S tdLoss(const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& q, const std::vector<int>& actions,
         const Eigen::Matrix<S, Eigen::Dynamic, 1>& targets, TdLoss kind,
         Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& gradQ) {
  const Eigen::Index n = q.cols();
  gradQ.setZero(q.rows(), n);
  S loss = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const S d = q(actions[j], j) - targets(j);
    if (kind == TdLoss::Squared || std::abs(d) <= S(1)) {
      loss += S(0.5) * d * d;
      gradQ(actions[j], j) = d / S(n);
    } else {
      loss += std::abs(d) - S(0.5);
      gradQ(actions[j], j) = (d > 0 ? S(1) : S(-1)) / S(n);
    }
  }
  return loss / S(n);
}

/// \brief DQfD's large-margin loss with several expert actions, averaged over the batch, and its gradient
/// with respect to q added into \p gradQ (times \p weight). For a column j whose label optimal_j (bit a: a
/// is optimal) is not 0: J_E = max_a [q(a, j) + margin * (a not optimal)] - max_{a optimal} q(a, j) >= 0, 0
/// exactly when some optimal action leads every other by at least the margin. Unlabelled columns add 0.
template <typename S>
S largeMarginLoss(const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& q,
                  const std::vector<std::uint8_t>& optimal, S margin, S weight,
                  Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& gradQ) {
  const Eigen::Index n = q.cols();
  S loss = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::uint8_t set = optimal[static_cast<std::size_t>(j)];
    if (set == 0) continue;
    Eigen::Index top = 0, expert = -1;
    S topValue = 0;
    for (Eigen::Index a = 0; a < q.rows(); ++a) {
      const bool isOptimal = (set >> a) & 1u;
      const S v = q(a, j) + (isOptimal ? S(0) : margin);
      if (a == 0 || v > topValue) top = a, topValue = v;
      if (isOptimal && (expert < 0 || q(a, j) > q(expert, j))) expert = a;
    }
    loss += topValue - q(expert, j);
    gradQ(top, j) += weight / S(n);
    gradQ(expert, j) -= weight / S(n);
  }
  return loss / S(n);
}

/// \brief The regret loss, averaged over the batch, and its gradient with respect to q added into \p gradQ
/// (times \p weight): exact-cost supervision of every action's score, not only the optimal one's. For a
/// column j with regrets rho (8 x n, a NaN column: no label) and e_j its highest-scoring optimal action
/// (rho = 0): J_R = 1/7 sum_{a != e} (q(a, j) - q(e, j) + rho(a, j))^2 / 2, 0 exactly when the scores'
/// differences are the regrets' (Q* up to a constant, in cells). Columns without an optimal action add 0.
template <typename S>
S regretLoss(const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& q,
             const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& regret,
             const std::vector<std::uint8_t>& optimal, S weight,
             Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& gradQ) {
  const Eigen::Index n = q.cols(), k = q.rows();
  S loss = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const std::uint8_t set = optimal[static_cast<std::size_t>(j)];
    if (set == 0 || std::isnan(regret(0, j))) continue;
    Eigen::Index e = -1;
    for (Eigen::Index a = 0; a < k; ++a)
      if (((set >> a) & 1u) && (e < 0 || q(a, j) > q(e, j))) e = a;
    for (Eigen::Index a = 0; a < k; ++a) {
      if (a == e) continue;
      const S d = q(a, j) - q(e, j) + regret(a, j);
      loss += S(0.5) * d * d / S(k - 1);
      gradQ(a, j) += weight * d / S((k - 1) * n);
      gradQ(e, j) -= weight * d / S((k - 1) * n);
    }
  }
  return loss / S(n);
}

/// \brief The correction shrinkage, averaged over the batch, and its gradient with respect to q added into
/// \p gradQ (times \p weight), for a network that adds its inputs \p x.middleRows(offset, 8) (the window
/// prior) to its outputs: with c = q - prior, the correction, J_C = sum_a (c(a, j) - mean_b c(b, j))^2 / 16.
/// Only the correction's differences between moves count (what the argmax reads), so the TD loss's level is
/// free; where the labels of one view disagree from map to map their expected pull is small, and the
/// shrinkage leaves the prior's choice there.
template <typename S>
S correctionShrinkage(const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& q,
                      const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& x, Eigen::Index offset,
                      S weight, Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>& gradQ) {
  const Eigen::Index n = q.cols(), k = q.rows();
  S loss = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Matrix<S, Eigen::Dynamic, 1> c = q.col(j) - x.col(j).segment(offset, k);
    const Eigen::Matrix<S, Eigen::Dynamic, 1> centred = c.array() - c.mean();
    loss += S(0.5) * centred.squaredNorm() / S(k);
    gradQ.col(j) += weight * centred / S(k * n);
  }
  return loss / S(n);
}

/// \brief What one update did.
struct UpdateStats {
  double loss{0.0};          ///< Mean TD loss of the batch.
  double marginLoss{0.0};    ///< Mean large-margin loss J_E of the batch (0 without marginWeight).
  double regretLoss{0.0};    ///< Mean regret loss J_R of the batch (0 without regretWeight).
  double shrinkage{0.0};     ///< Mean correction shrinkage J_C of the batch (0 without its weight).
  double gradientNorm{0.0};  ///< Before clipping.
  std::size_t batch{0};      ///< Samples in the batch.
};

/// \brief Online and target networks with their optimiser.
class DqnAgent {
 public:
  /// \brief A fresh agent for observations of \p observationSize, weights from \p rng; with \p inputSkip
  /// >= 0 its networks add the 8 inputs from there on to their outputs (Mlp::setInputSkip: the encoder's
  /// window prior, ObservationEncoder::priorOffset()).
  DqnAgent(int observationSize, const AgentConfig& config, std::mt19937_64& rng, int inputSkip = -1);
  /// \brief An agent around trained weights (target = online); the network's head (Mlp::dueling()) is its
  /// own, whatever config.dueling says.
  DqnAgent(Mlp online, const AgentConfig& config);

  /// \brief One gradient step on the transitions \p indices of \p store; syncs the target every targetSync.
  UpdateStats update(const TransitionStore& store, const std::vector<std::size_t>& indices);
  /// \brief argmax_a Q(obs, a); ties go to the lowest action.
  int greedyAction(const float* observation) const;
  /// \brief Q(obs, .) into \p q (8 values).
  void qValues(const float* observation, float* q) const;
  /// \brief Epsilon-greedy: a uniformly random action with probability \p epsilon, else greedyAction().
  int act(const float* observation, double epsilon, std::mt19937_64& rng) const;
  /// \brief As act(), but an exploratory move is drawn, with probability \p safeShare, among the moves
  /// \p allowed marks (all 8 when none is allowed).
  int act(const float* observation, double epsilon, double safeShare, const bool allowed[kActions],
          std::mt19937_64& rng) const;

  /// \brief The online network.
  const Mlp& online() const { return online_; }
  /// \brief The target network.
  const Mlp& target() const { return target_; }
  /// \brief Mutable access for checkpoints.
  Mlp& onlineMutable() { return online_; }
  /// \brief Mutable access for checkpoints.
  Mlp& targetMutable() { return target_; }
  /// \brief The optimiser (for checkpoints).
  Adam& optimiser() { return adam_; }
  const Adam& optimiser() const { return adam_; }
  /// \brief Updates done.
  long updates() const { return updates_; }
  /// \brief Sets the update count (for checkpoints).
  void setUpdates(long n) { updates_ = n; }
  /// \brief The configuration.
  const AgentConfig& config() const { return config_; }

 private:
  AgentConfig config_;
  Mlp online_, target_;
  Adam adam_;
  long updates_{0};
  Gradients grads_;
  Matrix s_, s2_, gradQ_, regret_;
  std::vector<int> actions_;
  std::vector<std::uint8_t> optimal_;
  mutable Matrix single_;
  mutable std::vector<Matrix> h_;  // qValues' scratch: each layer's output, and the outputs
  mutable Matrix hq_;
};

}  // namespace ompl_dqn::learning
