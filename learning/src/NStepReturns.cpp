#include "ompl_dqn/learning/NStepReturns.h"

#include <stdexcept>

namespace ompl_dqn::learning {

NStepReturns::NStepReturns(int n, double gamma) : n_(n), gamma_(gamma) {
  if (n < 1) throw std::invalid_argument("n-step must be at least 1");
}

void NStepReturns::emit(TransitionStore& store, std::size_t i, const float* next, bool terminal) {
  double ret = 0.0, g = 1.0;
  for (std::size_t k = i; k < steps_.size(); ++k) {
    ret += g * steps_[k].reward;
    g *= gamma_;
  }
  const Step& s = steps_[i];
  store.push({s.obs.data(), next, s.action, static_cast<float>(ret), terminal ? 0.0f : static_cast<float>(g),
              s.code, s.label.optimal, s.labelled ? s.label.regret : nullptr});
}

void NStepReturns::add(TransitionStore& store, const float* obs, int action, double reward, std::uint8_t code,
                       const MoveLabel* label, const float* next, bool terminal, bool ended) {
  steps_.push_back({std::vector<float>(obs, obs + store.observationSize()), action, reward, code,
                    label != nullptr, label ? *label : MoveLabel{}});
  if (steps_.size() - head_ == static_cast<std::size_t>(n_)) emit(store, head_++, next, terminal);
  if (ended) {
    for (; head_ < steps_.size(); ++head_) emit(store, head_, next, terminal);
    steps_.clear();
    head_ = 0;
  }
}

}  // namespace ompl_dqn::learning
