#pragma once
// Polyak averaging of a network's weights. Not installed.

#include "ompl_dqn/learning/Mlp.h"

namespace ompl_dqn::learning {

// Moves every weight of \p average a fraction \p tau towards \p online's.
inline void polyakStep(Mlp& average, const Mlp& online, float tau) {
  auto& avg = average.layers();
  const auto& cur = online.layers();
  for (std::size_t k = 0; k < avg.size(); ++k) {
    avg[k].w += tau * (cur[k].w - avg[k].w);
    avg[k].b += tau * (cur[k].b - avg[k].b);
  }
}

}  // namespace ompl_dqn::learning
