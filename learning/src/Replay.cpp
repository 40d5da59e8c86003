#include "ompl_dqn/learning/Replay.h"

#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string>

#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::learning {

TransitionStore::TransitionStore(std::size_t capacity, int observationSize)
    : capacity_(capacity), dim_(observationSize) {
  if (capacity == 0) throw std::invalid_argument("replay buffer capacity must be at least 1");
  if (observationSize < 1) throw std::invalid_argument("observation size must be positive");
  obs_.resize(capacity * dim_);
  nextObs_.resize(capacity * dim_);
  reward_.resize(capacity);
  discount_.resize(capacity);
  action_.resize(capacity);
  code_.resize(capacity);
  optimal_.resize(capacity);
  regret_.resize(capacity * kRegretSize);
}

void TransitionStore::push(const TransitionView& t) {
  std::copy(t.observation, t.observation + dim_, obs_.begin() + next_ * dim_);
  std::copy(t.nextObservation, t.nextObservation + dim_, nextObs_.begin() + next_ * dim_);
  reward_[next_] = t.reward;
  discount_[next_] = t.discount;
  action_[next_] = static_cast<std::uint8_t>(t.action);
  code_[next_] = t.code;
  optimal_[next_] = t.optimal;
  float* regret = regret_.data() + next_ * kRegretSize;
  if (t.regret)
    std::copy(t.regret, t.regret + kRegretSize, regret);
  else
    std::fill(regret, regret + kRegretSize, std::nanf(""));
  next_ = (next_ + 1) % capacity_;
  size_ = std::min(size_ + 1, capacity_);
}

TransitionView TransitionStore::at(std::size_t i) const {
  return {obs_.data() + i * dim_,
          nextObs_.data() + i * dim_,
          action_[i],
          reward_[i],
          discount_[i],
          code_[i],
          optimal_[i],
          regret(i)};
}

namespace {
template <typename T>
void put(std::ostream& out, const T& v) {
  out.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <typename T>
void get(std::istream& in, T& v) {
  if (!in.read(reinterpret_cast<char*>(&v), sizeof v)) throw std::runtime_error("truncated replay buffer");
}
template <typename T>
void putVec(std::ostream& out, const std::vector<T>& v, std::size_t n) {
  out.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}
template <typename T>
void getVec(std::istream& in, std::vector<T>& v, std::size_t n) {
  if (!in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T))))
    throw std::runtime_error("truncated replay buffer");
}
}  // namespace

void TransitionStore::write(std::ostream& out) const {
  put(out, static_cast<std::uint64_t>(capacity_));
  put(out, static_cast<std::int32_t>(dim_));
  put(out, static_cast<std::uint64_t>(size_));
  put(out, static_cast<std::uint64_t>(next_));
  putVec(out, obs_, size_ * dim_);
  putVec(out, nextObs_, size_ * dim_);
  putVec(out, reward_, size_);
  putVec(out, discount_, size_);
  putVec(out, action_, size_);
  putVec(out, code_, size_);
  putVec(out, optimal_, size_);
  putVec(out, regret_, size_ * kRegretSize);
}

void TransitionStore::read(std::istream& in) {
  std::uint64_t cap, size, next;
  std::int32_t dim;
  get(in, cap);
  get(in, dim);
  get(in, size);
  get(in, next);
  if (cap != capacity_ || dim != dim_ || size > cap || next >= cap)
    throw std::runtime_error("replay buffer shape differs from the configuration");
  size_ = size;
  next_ = next;
  getVec(in, obs_, size_ * dim_);
  getVec(in, nextObs_, size_ * dim_);
  getVec(in, reward_, size_);
  getVec(in, discount_, size_);
  getVec(in, action_, size_);
  getVec(in, code_, size_);
  getVec(in, optimal_, size_);
  getVec(in, regret_, size_ * kRegretSize);
  // Every field is used as an index or a number by the updates: check them all.
  if (size_ < capacity_ && next_ != size_)
    throw std::runtime_error("replay buffer: next slot differs from its size");
  for (std::size_t i = 0; i < size_; ++i) {
    if (action_[i] >= kActions)
      throw std::runtime_error("replay buffer: action " + std::to_string(action_[i]) + " of transition " +
                               std::to_string(i) + " is not in [0, 7]");
    if (!std::isfinite(reward_[i]) || !(discount_[i] >= 0.0f && discount_[i] <= 1.0f))
      throw std::runtime_error("replay buffer: bad reward or discount of transition " + std::to_string(i));
    for (std::size_t a = 0; a < kRegretSize; ++a) {
      const float g = regret_[i * kRegretSize + a];
      if (!std::isnan(g) && !(g >= 0.0f && g <= 1e3f))
        throw std::runtime_error("replay buffer: bad regret of transition " + std::to_string(i));
    }
  }
  const auto finite = [](const std::vector<float>& v, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  };
  if (!finite(obs_, size_ * dim_) || !finite(nextObs_, size_ * dim_))
    throw std::runtime_error("replay buffer: non-finite observation");
}

SampleStats UniformReplay::sample(const TransitionStore& store, std::size_t batch, std::mt19937_64& rng,
                                  std::vector<std::size_t>& out) {
  if (store.size() == 0) throw std::logic_error("sampling from an empty replay buffer");
  out.resize(batch);
  for (std::size_t i = 0; i < batch; ++i) out[i] = maps::uniformBelow(rng, store.size());
  return {batch, 0};
}

void ScreeningConfig::validate() const {
  if (maxPerKey < 1) throw std::invalid_argument("screening max_per_code must be at least 1");
  if (!(drawBudget >= 1.0)) throw std::invalid_argument("screening draw budget must be at least 1 x batch");
}

ScreenedReplay::ScreenedReplay(const ScreeningConfig& config) : config_(config) {
  config.validate();
  counts_.assign(256 * 8, 0);
}

SampleStats ScreenedReplay::sample(const TransitionStore& store, std::size_t batch, std::mt19937_64& rng,
                                   std::vector<std::size_t>& out) {
  if (store.size() == 0) throw std::logic_error("sampling from an empty replay buffer");
  out.clear();
  SampleStats stats;
  const std::size_t budget = static_cast<std::size_t>(config_.drawBudget * static_cast<double>(batch));
  const bool withAction = config_.key == ScreeningKey::CodeAndAction;
  while (out.size() < batch && stats.drawn < budget) {
    const std::size_t i = maps::uniformBelow(rng, store.size());
    ++stats.drawn;
    const std::size_t key =
        withAction ? store.code(i) * 8u + static_cast<std::size_t>(store.action(i)) : store.code(i);
    if (counts_[key] >= config_.maxPerKey) {
      ++stats.dropped;
      continue;
    }
    ++counts_[key];
    out.push_back(i);
  }
  for (std::size_t i : out)  // reset only what was touched
    counts_[withAction ? store.code(i) * 8u + static_cast<std::size_t>(store.action(i)) : store.code(i)] = 0;
  return stats;
}

std::unique_ptr<Replay> makeReplay(const std::string& name, const ScreeningConfig& screening) {
  if (name == "uniform") return std::make_unique<UniformReplay>();
  if (name == "screened") return std::make_unique<ScreenedReplay>(screening);
  throw std::invalid_argument("replay must be uniform or screened, got '" + name + "'");
}

}  // namespace ompl_dqn::learning
