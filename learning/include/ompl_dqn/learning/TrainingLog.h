#pragma once
/// \file TrainingLog.h
/// \brief The training log: one row per episode, and its CSV file OUTPUT.csv.

#include <map>
#include <string>
#include <vector>

namespace ompl_dqn::learning {

/// \brief One row of the CSV log.
struct EpisodeLog {
  int episode{0};             ///< 1-based.
  int steps{0};               ///< Steps of the episode.
  double episodeReturn{0.0};  ///< Undiscounted return.
  bool success{false};        ///< Reached the goal.
  double meanLoss{0.0};       ///< Mean TD loss of the updates in the episode (NaN: none).
  double epsilon{0.0};        ///< Epsilon at the episode's end.
  double screened{0.0};       ///< Fraction of candidates screening dropped in the episode.
  double wallTime{0.0};       ///< Seconds since the run began (across resumes).
  double evalSuccess{
      -1.0};  ///< Greedy success on the evaluation maps after this episode (-1: not evaluated).
  double evalCollision{-1.0};  ///< Fraction of evaluation rollouts that collided (-1: not evaluated).
};

/// \brief The validation's success per family (general map set): one CSV column eval_<family> each.
struct FamilyColumns {
  std::vector<std::string> families;             ///< Family names, in column order.
  std::map<int, std::vector<double>> byEpisode;  ///< Episode -> success per family (NaN: no query).
};

/// \brief The CSV text of \p rows, header first; after eval_collision one column per family of \p columns.
std::string csvText(const std::vector<EpisodeLog>& rows, const FamilyColumns& columns = {});

/// \brief The eval_<family> values of \p columns' families that the CSV file \p file (an earlier writeCsv of
/// the run) holds for episodes up to \p lastEpisode, read into columns.byEpisode: the checkpoint keeps the
/// rows, not these, so a resumed run's log keeps them from here. A missing file or column leaves them unset.
void readFamilyColumns(const std::string& file, int lastEpisode, FamilyColumns& columns);

/// \brief Writes \p rows to the CSV file \p file atomically (the trainer does at every checkpoint and at
/// the end, so a reader sees the rows of the last checkpoint, never those of a deleted file).
void writeCsv(const std::string& file, const std::vector<EpisodeLog>& rows,
              const FamilyColumns& columns = {});

}  // namespace ompl_dqn::learning
