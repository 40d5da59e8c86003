#pragma once
/// \file ExperimentSchedule.h
/// \brief Which runs the paper's comparison trains (ompl_dqn reproduce): settings x map kinds x the two
/// replays x seeds, then the ablation arms of the project's defaults.

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_dqn::learning {

/// \brief One trained run of the experiment.
struct ExperimentRun {
  std::string setting;  ///< "paper", "curriculum", "defaults", or an ablation arm ("cap=2", ...).
  std::string kind;     ///< Map kind: "complex" or "simple".
  std::string replay;   ///< "uniform" or "screened".
  std::uint64_t seed{1};
  /// \brief File-name stem: SETTING_KIND_REPLAY_sSEED, with '=' and '+' of an arm made '_'.
  std::string name() const;
  /// \brief Same setting, kind, replay and seed.
  friend bool operator==(const ExperimentRun& a, const ExperimentRun& b) {
    return a.setting == b.setting && a.kind == b.kind && a.replay == b.replay && a.seed == b.seed;
  }
};

/// \brief What the experiment is asked to run.
struct ExperimentPlan {
  std::vector<std::string> settings{"paper", "curriculum", "defaults"};  ///< Settings, in order.
  std::vector<std::string> kinds{"complex", "simple"};                   ///< Map kinds, in order.
  int seeds{5};                                                          ///< Seeds 1..seeds of every arm.
  /// \brief Seeds of each ablation arm (0: none). Ablations vary the defaults setting, so they are run only
  /// when settings holds "defaults".
  int ablationSeeds{3};
  std::vector<std::string> ablationKinds{"complex"};  ///< Kinds the ablations run on (those also in kinds).
  /// \brief Whether the ablation arms are scheduled: ablationSeeds > 0 and settings holds "defaults".
  bool hasAblations() const;
};

/// \brief The ablation arms of the defaults (screened replay): key=code+action, cap=2, double-dqn=off,
/// no-progress-term.
const std::vector<std::string>& ablationArms();

/// \brief Every run of \p plan: settings x kinds x {uniform, screened} x seeds 1..seeds, then, when
/// plan.hasAblations(), ablation arms x ablation kinds x seeds 1..ablationSeeds with screened replay.
std::vector<ExperimentRun> scheduleRuns(const ExperimentPlan& plan);

}  // namespace ompl_dqn::learning
