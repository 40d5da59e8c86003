#pragma once
/// \file NStepReturns.h
/// \brief n-step returns: the steps of one episode become transitions (s_t, a_t, sum_k gamma^k r_{t+k},
/// s_{t+n}).

#include <cstdint>
#include <vector>

#include "ompl_dqn/learning/Replay.h"

namespace ompl_dqn::learning {

/// \brief Collects the steps of one episode and stores n-step transitions as they complete. With n = 1 it
/// stores each step as it comes. At the episode's end the last steps are stored with the shorter returns that
/// remain; their discount is gamma^(steps left), or 0 when the episode ended in a terminal state.
class NStepReturns {
 public:
  /// \brief n >= 1 steps per return, discount \p gamma.
  NStepReturns(int n, double gamma);
  /// \brief Adds the step (s = \p obs, \p action, \p reward, screening \p code, exact-cost \p label, null
  /// for none) that led to \p next; \p terminal: \p next is terminal; \p ended: the episode ends with this
  /// step (terminal or truncated).
  void add(TransitionStore& store, const float* obs, int action, double reward, std::uint8_t code,
           const MoveLabel* label, const float* next, bool terminal, bool ended);

 private:
  void emit(TransitionStore& store, std::size_t i, const float* next, bool terminal);
  struct Step {
    std::vector<float> obs;
    int action;
    double reward;
    std::uint8_t code;
    bool labelled;
    MoveLabel label;
  };
  int n_;
  double gamma_;
  std::vector<Step> steps_;
  std::size_t head_{0};
};

}  // namespace ompl_dqn::learning
