#pragma once
/// \file Evaluation.h
/// \brief Greedy evaluation during training: rollouts of the current network on unseen solvable paper maps.

#include <cstdint>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/RandomWorld.h"

namespace ompl_dqn::learning {

/// \brief Outcome of greedy rollouts on a map set.
struct Evaluation {
  double success{0.0};    ///< Fraction that reached the goal.
  double collision{0.0};  ///< Fraction that ended in a collision.
  double truncated{0.0};  ///< Fraction that ran out of steps (loops).
};

/// \brief \p count unseen solvable paper maps from their own \p seed (never used for training maps): half
/// complex, half simple, or all with \p obstacles obstacles when it is > 0.
std::vector<maps::RandomWorld> evaluationWorlds(int count, std::uint64_t seed, int obstacles);

/// \brief Greedy rollouts (no safeguards) of \p agent on the paper's protocol over \p worlds.
Evaluation evaluateGreedy(const DqnAgent& agent, const ObservationEncoder& encoder,
                          const std::vector<maps::RandomWorld>& worlds, const MdpConfig& mdp);

}  // namespace ompl_dqn::learning
