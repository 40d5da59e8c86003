#pragma once
/// \file Evaluation.h
/// \brief Greedy evaluation during training: rollouts of the current network on unseen solvable paper maps,
/// or (general map set) on validation queries drawn from the training mixture with the evaluation seed.

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/MapMixture.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/RandomWorld.h"

namespace ompl_dqn::learning {

/// \brief Outcome of greedy rollouts on a map set.
struct Evaluation {
  double success{0.0};    ///< Fraction that reached the goal.
  double collision{0.0};  ///< Fraction that ended in a collision.
  double truncated{0.0};  ///< Fraction that ran out of steps (loops).
  /// \brief Success per family, in the order of the families asked for (NaN: no query of the family).
  std::vector<double> familySuccess;
};

/// \brief A validation query: a map of the mixture, a start and a goal connected to it.
struct ValidationQuery {
  std::shared_ptr<const maps::OccupancyGrid> grid;  ///< The map.
  maps::Cell start;                                 ///< Start (free).
  maps::Cell goal;                                  ///< Goal (free, connected to start).
  std::string family;                               ///< The map's family.
};

/// \brief \p count unseen solvable paper maps from their own \p seed (never used for training maps): half
/// complex, half simple, or all with \p obstacles obstacles when it is > 0. Returns what was made so far
/// when \p stop becomes true.
std::vector<maps::RandomWorld> evaluationWorlds(int count, std::uint64_t seed, int obstacles,
                                                const std::atomic<bool>* stop = nullptr);

/// \brief \p count queries drawn from \p mixture with their own \p seed (never a training seed): each a map
/// (MapMixture::draw) and a pair over its free space, any direction, short to across (maps::drawQuery).
/// Returns what was made so far when \p stop becomes true.
std::vector<ValidationQuery> validationQueries(const MapMixture& mixture, int count, std::uint64_t seed,
                                               const std::atomic<bool>* stop = nullptr);

/// \brief The move the greedy network takes from \p agent towards \p goal, in the world's frame: the
/// observation is encoded (into \p observation, ObservationEncoder::size() floats) in the encoder's frame s,
/// and the world action is the one that applySymmetryToAction(s, .) maps to the network's argmax.
int greedyWorldAction(const DqnAgent& agent, const ObservationEncoder& encoder,
                      const maps::OccupancyGrid& grid, maps::Cell agentCell, maps::Cell goal,
                      const std::vector<std::uint16_t>& visits, float* observation);

/// \brief Greedy rollouts of \p agent on the paper's protocol over \p worlds. Without \p safeguards the
/// plain greedy policy in the MDP (its step limit; a collision ends it); with them the rollout DQNPlanner
/// takes (plannerSafeguards(): invalid moves masked, revisits avoided, the step limit 4 (width + height), no
/// fallback), where no rollout collides and truncated counts every miss.
Evaluation evaluateGreedy(const DqnAgent& agent, const ObservationEncoder& encoder,
                          const std::vector<maps::RandomWorld>& worlds, const MdpConfig& mdp,
                          bool safeguards = false);

/// \brief The same on \p queries; familySuccess follows \p families.
Evaluation evaluateGreedy(const DqnAgent& agent, const ObservationEncoder& encoder,
                          const std::vector<ValidationQuery>& queries,
                          const std::vector<std::string>& families, const MdpConfig& mdp,
                          bool safeguards = false);

}  // namespace ompl_dqn::learning
