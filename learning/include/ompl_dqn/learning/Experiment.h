#pragma once
/// \file Experiment.h
/// \brief The paper's experiment (section 3) as reusable pieces: its test protocol, a policy scored on a map
/// set, intervals over seeds, and the convergence criteria read off a training log.

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/learning/Trainer.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/RandomWorld.h"

namespace ompl_dqn::learning {

/// \brief A mean with its two-sided confidence interval.
struct Interval {
  double mean{0.0};  ///< Sample mean (NaN: no samples).
  double low{0.0};   ///< Lower end (the mean itself when there is one sample).
  double high{0.0};  ///< Upper end.
  int n{0};          ///< Samples.
};

/// \brief Mean of \p samples with the Student-t interval at \p confidence (NaN values are skipped).
Interval meanInterval(const std::vector<double>& samples, double confidence = 0.95);

/// \brief What one policy did on one map set.
struct PolicyOutcome {
  int maps{0};                       ///< Queries.
  int successes{0};                  ///< Queries whose path reached the goal.
  std::vector<double> lengthRatios;  ///< Path length / grid optimum, one per success.
  /// \brief successes / maps (0 for no maps).
  double successRate() const;
  /// \brief Median of lengthRatios (NaN: no success).
  double medianLengthRatio() const;
};

/// \brief The paper's test maps: \p count solvable 20 x 20 worlds with \p obstacles obstacle cells, start
/// top-left, goal bottom-right, drawn from \p seed.
std::vector<maps::RandomWorld> protocolMaps(int obstacles, int count, std::uint64_t seed);

/// \brief The paper's plain greedy policy: every safeguard off.
RolloutOptions plainGreedy();
/// \brief DQNPlanner's and GridGreedy's default safeguards (mask invalid moves, avoid revisits, no fallback).
RolloutOptions plannerSafeguards();

/// \brief The scores DQNPlanner gives moves: the network's Q-values of the encoded state. \p agent and
/// \p encoder must outlive the scorer; one scorer per thread. \p precision: the forward pass's (the
/// evaluations' default is the fp32 reference; DQNPlanner's is int8).
ActionScorer networkScorer(const DqnAgent& agent, const ObservationEncoder& encoder,
                           Precision precision = Precision::Float32);

/// \brief A policy under test: its move scores and, for a model in the canonical frame, the frame its ties
/// break in (as DQNPlanner's).
struct TestedPolicy {
  std::string name;    ///< As the tables name it.
  ActionScorer score;  ///< The scores (one TestedPolicy per thread: scorers keep buffers).
  FrameFn frame;       ///< Tie frame (empty: the world's).
  /// \brief \p options with this policy's tie frame.
  RolloutOptions with(RolloutOptions options) const;
};

/// \brief The network as DQNPlanner rolls it out: networkScorer() and, when \p encoder uses the canonical
/// frame, its frame for ties. \p agent and \p encoder must outlive the policy.
TestedPolicy modelPolicy(const std::string& name, const DqnAgent& agent, const ObservationEncoder& encoder,
                         Precision precision = Precision::Float32);

/// \brief The non-learned controls: GridGreedy, GridWindow (a window of \p windowRadius) and GridWindow
/// penalty 0.5 (the same with a visited-cell penalty of 0.5 in its search).
std::vector<TestedPolicy> controlPolicies(int windowRadius = 4);

/// \brief The test seed of the general planner's query sets (never a training or validation seed; 2025 until
/// the regret loss, whose choice was made on seed 77).
inline constexpr std::uint64_t kGeneralTestSeed = 2026;

/// \brief \p count maps of \p family at \p side x \p side with one query each over free space, at least
/// side / 4 apart (maps::drawQuery), from an engine of \p seed, \p side and \p family.
std::vector<maps::RandomWorld> familyTestQueries(maps::MapFamily family, int side, int count,
                                                 std::uint64_t seed = kGeneralTestSeed);

/// \brief Rolls \p policy out on every world (its start to its goal) under \p options. When \p paths is
/// given, it receives every path, reached or not.
PolicyOutcome evaluatePolicy(const std::vector<maps::RandomWorld>& worlds, const ActionScorer& policy,
                             const RolloutOptions& options,
                             std::vector<std::vector<maps::Cell>>* paths = nullptr);

/// \brief Length in cells of a cell path (1 a straight step, sqrt 2 a diagonal one).
double pathLength(const std::vector<maps::Cell>& path);

/// \brief Loss convergence: the first episode from which the moving average (over \p window episodes) of
/// the mean TD loss stays within a factor (1 +- \p tolerance) of its final level, the mean loss of the last
/// tenth of the episodes. 0 when the log holds no loss.
int lossConvergenceEpisode(const std::vector<EpisodeLog>& log, int window = 100, double tolerance = 0.25);

/// \brief The first evaluated episode whose greedy success on the evaluation maps is at least \p threshold
/// (0: never).
int firstEvaluationAtLeast(const std::vector<EpisodeLog>& log, double threshold);

/// \brief The first evaluated episode from which every later evaluation stays at least \p threshold
/// (0: never).
int evaluationStaysAtLeast(const std::vector<EpisodeLog>& log, double threshold);

}  // namespace ompl_dqn::learning
