#include "ompl_dqn/learning/DqnAgent.h"

#include <cmath>
#include <stdexcept>

#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::learning {

void AgentConfig::validate() const {
  if (hidden.empty()) throw std::invalid_argument("hidden: the network needs at least one hidden layer");
  for (int h : hidden)
    if (h < 1 || h > 4096) throw std::invalid_argument("hidden: layer sizes must be in [1, 4096]");
  adam.validate();
  if (!(gamma > 0.0 && gamma <= 1.0)) throw std::invalid_argument("gamma must be in (0, 1]");
  if (!(gradientClip >= 0.0)) throw std::invalid_argument("gradient clip must be >= 0");
  if (targetSync < 1) throw std::invalid_argument("target sync must be at least 1 update");
  if (!(advantageLearning >= 0.0 && advantageLearning < 1.0))
    throw std::invalid_argument("advantage learning alpha must be in [0, 1)");
  if (!(marginWeight >= 0.0 && marginWeight <= 1e3))
    throw std::invalid_argument("margin weight must be in [0, 1000]");
  if (!(margin > 0.0 && margin <= 1e3)) throw std::invalid_argument("margin must be in (0, 1000]");
  if (!(labelVisitPenalty >= 0.0 && labelVisitPenalty <= 8.0))
    throw std::invalid_argument("label visit penalty must be in [0, 8]");
  if (!(correctionShrinkage >= 0.0 && correctionShrinkage <= 1e3))
    throw std::invalid_argument("correction shrinkage must be in [0, 1000]");
  if (labelHorizon < 0 || labelHorizon > 32) throw std::invalid_argument("label horizon must be in [0, 32]");
  if (!(regretWeight >= 0.0 && regretWeight <= 1e3))
    throw std::invalid_argument("regret weight must be in [0, 1000]");
}

double EpsilonSchedule::value(long step) const {
  if (step >= decaySteps) return end;
  const double f = static_cast<double>(step) / static_cast<double>(decaySteps);
  if (exponential) return start * std::pow(end / start, f);
  return start + (end - start) * f;
}

void EpsilonSchedule::validate() const {
  if (!(start >= 0.0 && start <= 1.0) || !(end >= 0.0 && end <= 1.0))
    throw std::invalid_argument("epsilon start and end must be in [0, 1]");
  if (decaySteps < 1) throw std::invalid_argument("epsilon decay steps must be at least 1");
  if (exponential && (start <= 0.0 || end <= 0.0))
    throw std::invalid_argument("exponential epsilon needs start, end > 0");
  if (!(safeShare >= 0.0 && safeShare <= 1.0))
    throw std::invalid_argument("safe exploration share must be in [0, 1]");
}

namespace {
std::vector<int> layerSizes(int in, const std::vector<int>& hidden, bool dueling) {
  std::vector<int> s{in};
  s.insert(s.end(), hidden.begin(), hidden.end());
  s.push_back(dueling ? kActions + 1 : kActions);  // the dueling head: a value and 8 advantages
  return s;
}
Mlp withHead(Mlp net, bool dueling, int inputSkip) {
  net.setDueling(dueling);
  net.setInputSkip(inputSkip);
  return net;
}
}  // namespace

DqnAgent::DqnAgent(int observationSize, const AgentConfig& config, std::mt19937_64& rng, int inputSkip)
    : DqnAgent(
          (config.validate(), withHead(Mlp(layerSizes(observationSize, config.hidden, config.dueling), rng),
                                       config.dueling, inputSkip)),
          config) {}

DqnAgent::DqnAgent(Mlp online, const AgentConfig& config)
    : config_(config), online_(std::move(online)), target_(online_), adam_(online_, config.adam) {
  config.validate();
  if (online_.outputSize() != kActions) throw std::invalid_argument("the network must have 8 outputs");
}

UpdateStats DqnAgent::update(const TransitionStore& store, const std::vector<std::size_t>& indices) {
  const Eigen::Index n = static_cast<Eigen::Index>(indices.size()), d = store.observationSize();
  if (n == 0) throw std::invalid_argument("update with an empty batch");
  s_.resize(d, n);
  s2_.resize(d, n);
  Vector r(n), disc(n);
  actions_.resize(indices.size());
  optimal_.resize(indices.size());
  if (config_.regretWeight > 0.0) regret_.resize(kActions, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const TransitionView t = store.at(indices[j]);
    s_.col(j) = Eigen::Map<const Vector>(t.observation, d);
    s2_.col(j) = Eigen::Map<const Vector>(t.nextObservation, d);
    r(j) = t.reward;
    disc(j) = t.discount;
    actions_[j] = t.action;
    optimal_[j] = t.optimal;
    if (config_.regretWeight > 0.0) regret_.col(j) = Eigen::Map<const Vector>(t.regret, kActions);
  }
  const Matrix qNextTarget = target_.predict(s2_);
  Vector y;
  if (config_.doubleDqn) {
    const Matrix qNextOnline = online_.predict(s2_);
    y = tdTargets<float>(r, disc, qNextTarget, &qNextOnline);
  } else {
    y = tdTargets<float>(r, disc, qNextTarget, nullptr);
  }
  if (config_.advantageLearning > 0.0)
    advantageLearningCorrection<float>(y, target_.predict(s_), actions_,
                                       static_cast<float>(config_.advantageLearning));
  const Matrix& q = online_.forward(s_);
  UpdateStats stats;
  stats.batch = indices.size();
  stats.loss = tdLoss<float>(q, actions_, y, config_.loss, gradQ_);
  if (config_.marginWeight > 0.0)
    stats.marginLoss = largeMarginLoss<float>(q, optimal_, static_cast<float>(config_.margin),
                                              static_cast<float>(config_.marginWeight), gradQ_);
  if (config_.regretWeight > 0.0)
    stats.regretLoss =
        regretLoss<float>(q, regret_, optimal_, static_cast<float>(config_.regretWeight), gradQ_);
  if (config_.correctionShrinkage > 0.0 && online_.inputSkip() >= 0)
    stats.shrinkage = correctionShrinkage<float>(q, s_, online_.inputSkip(),
                                                 static_cast<float>(config_.correctionShrinkage), gradQ_);
  online_.backward(gradQ_, grads_);
  stats.gradientNorm = clipGradientNorm(grads_, config_.gradientClip);
  if (std::isfinite(stats.loss) && std::isfinite(stats.gradientNorm)) adam_.step(online_, grads_);
  if (++updates_ % config_.targetSync == 0) target_ = online_;
  return stats;
}

void DqnAgent::qValues(const float* observation, float* q) const {
  online_.predictSample(observation, q, h_, hq_);
}

int DqnAgent::greedyAction(const float* observation) const {
  float q[kActions];
  qValues(observation, q);
  int best = 0;
  for (int a = 1; a < kActions; ++a)
    if (q[a] > q[best]) best = a;
  return best;
}

int DqnAgent::act(const float* observation, double epsilon, std::mt19937_64& rng) const {
  if (maps::uniform01(rng) < epsilon) return static_cast<int>(maps::uniformBelow(rng, kActions));
  return greedyAction(observation);
}

int DqnAgent::act(const float* observation, double epsilon, double safeShare, const bool allowed[kActions],
                  std::mt19937_64& rng) const {
  if (maps::uniform01(rng) >= epsilon) return greedyAction(observation);
  int choices[kActions], n = 0;
  if (safeShare > 0.0 && maps::uniform01(rng) < safeShare)
    for (int a = 0; a < kActions; ++a)
      if (allowed[a]) choices[n++] = a;
  if (n == 0) return static_cast<int>(maps::uniformBelow(rng, kActions));
  return choices[maps::uniformBelow(rng, static_cast<std::uint64_t>(n))];
}

}  // namespace ompl_dqn::learning
