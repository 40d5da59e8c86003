#pragma once
/// \file Trainer.h
/// \brief Training: episodes on maps read through the OctoMap path, epsilon-greedy steps, replay updates,
/// periodic greedy evaluation on unseen maps, a CSV log, resumable checkpoints and the model file.

#include <atomic>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Evaluation.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/TrainerConfig.h"
#include "ompl_dqn/learning/TrainingLog.h"

namespace ompl_dqn::learning {

struct EpisodeSetting;

/// \brief A stop request came while the trainer prepared its maps (before any episode).
class TrainingStopped : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief Progress callback: after every episode.
using ProgressFn = std::function<void(const EpisodeLog&, const TrainerConfig&)>;

/// \brief Runs training.
class Trainer {
 public:
  /// \brief Validates \p config and prepares maps (writing the pool's .bt files beside the output). Throws
  /// TrainingStopped when \p stop becomes true while the maps are made.
  explicit Trainer(const TrainerConfig& config, const std::atomic<bool>* stop = nullptr);
  ~Trainer();

  /// \brief Resumes from OUTPUT.ckpt; throws ModelFileError when it is missing, corrupt or from another
  /// config.
  void resume();
  /// \brief Runs until config.episodes episodes are done or \p stop becomes true (then a checkpoint and the
  /// model so far are written, the model marked "interrupted"). Writes the CSV log with every checkpoint,
  /// checkpoints and, at the end, the model file (the best evaluated network; before any evaluation, the
  /// averaged or current one). Its metadata records how every training map was projected. Throws std::runtime_error when the loss turns NaN or infinite (the last
  /// checkpoint and the CSV stay as they were then).
  void run(const std::atomic<bool>* stop = nullptr, const ProgressFn& progress = {});

  /// \brief Greedy rollouts (no safeguards) of \p agent on the paper's protocol over \p maps.
  static Evaluation evaluate(const DqnAgent& agent, const ObservationEncoder& encoder,
                             const std::vector<maps::RandomWorld>& maps, const MdpConfig& mdp);
  /// \brief The episodes logged so far.
  const std::vector<EpisodeLog>& log() const;
  /// \brief The agent.
  const DqnAgent& agent() const;
  /// \brief What the training maps are and what was read (families and their counts, the user's files).
  std::string mapsSummary() const;
  /// \brief Environment steps and updates done so far.
  long environmentSteps() const;

 private:
  struct State;
  EpisodeLog runEpisode(const EpisodeSetting& setting);
  void evaluate(EpisodeLog& row);
  void writeCheckpoint();
  void writeModel(bool interrupted);
  std::unique_ptr<State> s_;
};

/// \brief The model file content for \p agent under \p config.
Model makeModel(const DqnAgent& agent, const TrainerConfig& config, const std::vector<EpisodeLog>& log);

}  // namespace ompl_dqn::learning
