#pragma once
/// \file Replay.h
/// \brief Experience replay: the paper's baseline (uniform) and its similarity screening, behind one
/// interface.

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace ompl_dqn::learning {

/// \brief One stored transition (observations are copied into the buffer's storage).
struct TransitionView {
  const float* observation{nullptr};      ///< s, EncoderConfig::size() floats.
  const float* nextObservation{nullptr};  ///< s' (after n steps with n-step returns).
  int action{0};                          ///< a, 0..7.
  float reward{0.0f};                     ///< r (the n-step discounted sum with n-step returns).
  float discount{0.0f};                   ///< gamma^n for a bootstrapping target, 0 when s' is terminal.
  std::uint8_t code{0};                   ///< The screening code of s.
  /// \brief Exact-cost label of s: bit a set for each optimal action (in the frame s is encoded in), from
  /// the grid's reverse Dijkstra; 0 for no label (the margin loss skips the transition).
  std::uint8_t optimal{0};
  /// \brief Exact-cost regrets of s: for each action (in the frame s is encoded in), its step cost plus the
  /// optimal cost-to-go after it minus the optimal cost-to-go of s, capped (ExactCost.h: kRegretCap); 8
  /// floats, or null for none (stored as NaN: the regret loss skips the transition).
  const float* regret{nullptr};
};

/// \brief A state's exact-cost label as the trainer computes it (ExactCost.h) and stores it: the optimal
/// actions (TransitionView::optimal) and every action's regret (TransitionView::regret).
struct MoveLabel {
  std::uint8_t optimal{0};
  float regret[8]{};
};

/// \brief Fixed-capacity ring buffer of transitions, structure of arrays.
class TransitionStore {
 public:
  /// \brief Room for \p capacity transitions of observations of \p observationSize floats.
  TransitionStore(std::size_t capacity, int observationSize);
  /// \brief Appends, overwriting the oldest when full.
  void push(const TransitionView& t);
  /// \brief Transitions held.
  std::size_t size() const { return size_; }
  /// \brief Capacity.
  std::size_t capacity() const { return capacity_; }
  /// \brief Observation length.
  int observationSize() const { return dim_; }
  /// \brief Transition \p i (0 <= i < size(); storage order).
  TransitionView at(std::size_t i) const;
  /// \brief Screening code of transition \p i.
  std::uint8_t code(std::size_t i) const { return code_[i]; }
  /// \brief Action of transition \p i.
  int action(std::size_t i) const { return action_[i]; }
  /// \brief Exact-cost label of transition \p i (TransitionView::optimal).
  std::uint8_t optimal(std::size_t i) const { return optimal_[i]; }
  /// \brief Exact-cost regrets of transition \p i (TransitionView::regret; NaN when it had none).
  const float* regret(std::size_t i) const { return regret_.data() + i * kRegretSize; }
  /// \brief Writes the buffer (for checkpoints).
  void write(std::ostream& out) const;
  /// \brief Reads what write() wrote; throws std::runtime_error on a mismatch.
  void read(std::istream& in);

 private:
  std::size_t capacity_, size_{0}, next_{0};
  int dim_;
  static constexpr std::size_t kRegretSize = 8;  // one per action
  std::vector<float> obs_, nextObs_, reward_, discount_, regret_;
  std::vector<std::uint8_t> action_, code_, optimal_;
};

/// \brief What one batch draw did.
struct SampleStats {
  std::size_t drawn{0};    ///< Candidates drawn.
  std::size_t dropped{0};  ///< Candidates rejected by screening.
};

/// \brief The replay interface: the same for uniform and screened sampling, so experiments swap them freely.
class Replay {
 public:
  virtual ~Replay() = default;
  /// \brief Draws up to \p batch indices into \p out (cleared first) from \p store using \p rng.
  /// Throws std::logic_error when the store is empty.
  virtual SampleStats sample(const TransitionStore& store, std::size_t batch, std::mt19937_64& rng,
                             std::vector<std::size_t>& out) = 0;
  /// \brief "uniform" or "screened".
  virtual std::string name() const = 0;
};

/// \brief The paper's baseline: indices drawn uniformly with replacement.
class UniformReplay : public Replay {
 public:
  SampleStats sample(const TransitionStore& store, std::size_t batch, std::mt19937_64& rng,
                     std::vector<std::size_t>& out) override;
  std::string name() const override { return "uniform"; }
};

/// \brief What screening compares.
enum class ScreeningKey {
  Code,           ///< The 3 x 3 obstacle code of s (the paper).
  CodeAndAction,  ///< Code and action.
};

/// \brief Options of similarity screening.
struct ScreeningConfig {
  ScreeningKey key{ScreeningKey::Code};  ///< What makes two samples "the same".
  int maxPerKey{1};                      ///< Samples of one key a batch may hold.
  double drawBudget{4.0};                ///< Candidates drawn at most, as a multiple of the batch size.
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
};

/// \brief The paper's similarity screening (section 2.1): candidates are drawn uniformly and one is dropped
/// when the batch already holds maxPerKey samples of its key; drawing stops when the batch is full or the
/// budget is spent, so a batch may come out smaller than asked.
class ScreenedReplay : public Replay {
 public:
  /// \brief Validates \p config.
  explicit ScreenedReplay(const ScreeningConfig& config = {});
  SampleStats sample(const TransitionStore& store, std::size_t batch, std::mt19937_64& rng,
                     std::vector<std::size_t>& out) override;
  std::string name() const override { return "screened"; }
  /// \brief The configuration.
  const ScreeningConfig& config() const { return config_; }

 private:
  ScreeningConfig config_;
  std::vector<std::uint16_t> counts_;  // per key, reset each batch
};

/// \brief "uniform" or "screened" (with \p screening); throws std::invalid_argument otherwise.
std::unique_ptr<Replay> makeReplay(const std::string& name, const ScreeningConfig& screening = {});

}  // namespace ompl_dqn::learning
