#pragma once
/// \file Checkpoint.h
/// \brief The checkpoint file OUTPUT.ckpt: everything a run needs to continue bit for bit (the agent and its
/// optimiser, the engine, the replay buffer, the log, the best network). A versioned binary framed like the
/// model file (magic, version, length, CRC-32); every field is checked on load.

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/Replay.h"
#include "ompl_dqn/learning/TrainerConfig.h"
#include "ompl_dqn/learning/TrainingLog.h"
#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::learning {

/// \brief Where a run stands, besides its agent, engine and replay buffer.
struct RunProgress {
  int episode{0};               ///< Episodes done (those without a usable start-goal pair included).
  long environmentSteps{0};     ///< Environment steps so far.
  std::vector<EpisodeLog> log;  ///< The rows so far.
  double bestEvaluation{-1.0};  ///< Best greedy success so far (-1: none yet).
  int bestEpisode{0};           ///< Episode of the best evaluation.
  Mlp best;                     ///< The network of the best evaluation.
  Mlp averaged;                 ///< Polyak average of the online network.
  double wallTime{0.0};         ///< Seconds of training so far, across resumes.
};

/// \brief Current checkpoint format version.
inline constexpr std::uint32_t kCheckpointVersion = 4;  // 3: exact-cost labels; 4: their regrets

/// \brief The options of \p config that shape a run, as the text a checkpoint records (only a run with the
/// same text may resume from it).
std::string checkpointFingerprint(const TrainerConfig& config);

/// \brief Writes the checkpoint \p file atomically; \p fingerprint names the options of the run.
void saveCheckpoint(const std::string& file, const std::string& fingerprint, const DqnAgent& agent,
                    const maps::Rng& rng, const TransitionStore& store, const RunProgress& progress);

/// \brief Reads the checkpoint \p file into \p agent, \p rng, \p store and \p progress (whose shapes give
/// the expected ones). Throws ModelFileError naming the file and the fault (wrong magic or version, checksum,
/// another run's \p fingerprint, a field out of range, trailing data); then only \p store may have changed
/// (it is read in place, not copied).
void loadCheckpoint(const std::string& file, const std::string& fingerprint, DqnAgent& agent, maps::Rng& rng,
                    TransitionStore& store, RunProgress& progress);

}  // namespace ompl_dqn::learning
