#pragma once
/// \file ExperimentSchedule.h
/// \brief Which runs the paper's comparison trains (ompl_dqn reproduce): settings x map kinds x the two
/// replays x seeds (the general setting once per seed: it trains on the map mixture, not on a kind), then
/// the ablation arms of the paper-world defaults and of the general planner.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "ompl_dqn/learning/TrainerConfig.h"

namespace ompl_dqn::learning {

/// \brief One trained run of the experiment.
struct ExperimentRun {
  std::string setting;  ///< "paper", "curriculum", "defaults", "general", or an ablation arm ("cap=2", ...).
  std::string kind;     ///< Map kind: "complex" or "simple"; "mixture" for the general setting and its arms.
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
  /// \brief Settings, in order.
  std::vector<std::string> settings{"paper", "curriculum", "defaults", "general"};
  std::vector<std::string> kinds{"complex", "simple"};  ///< Map kinds, in order.
  int seeds{5};                                         ///< Seeds 1..seeds of every arm.
  /// \brief Seeds of each ablation arm (0: none). Arms vary the defaults or the general setting, so each
  /// one is run only when settings holds the setting it varies.
  int ablationSeeds{3};
  /// \brief Kinds the defaults' ablations run on (those also in kinds).
  std::vector<std::string> ablationKinds{"complex"};
  /// \brief Whether the defaults' arms are scheduled: ablationSeeds > 0 and settings holds "defaults".
  bool hasAblations() const;
  /// \brief Whether the general setting's arms are scheduled: ablationSeeds > 0 and settings holds
  /// "general".
  bool hasGeneralAblations() const;
};

/// \brief An ablation arm: a setting's training config with one change.
struct AblationArm {
  std::string name;                          ///< Its setting name in the schedule, runs.csv and RESULTS.md.
  std::function<void(TrainerConfig&)> vary;  ///< The change to the varied setting's config.
};

/// \brief The arms of the defaults (TrainerConfig::paperWorlds(), screened replay): key=code+action,
/// cap=2, double-dqn=off, no-progress-term.
const std::vector<AblationArm>& ablationArms();

/// \brief The arms of the general setting (TrainerConfig{}, screened replay): regret-weight=0 (no exact-cost
/// supervision: TD alone), margin-loss (DQfD's large-margin loss, weight 10, in place of the regret loss),
/// label-visit-penalty=0 (labels blind to the visited cells), window-prior=off, canonical-frame=off,
/// step-cost=0.01, coarse-radius=2, dueling=on (the dueling head, AgentConfig::dueling). An arm is one line of
/// this table.
const std::vector<AblationArm>& generalAblationArms();

/// \brief The arm named \p name of either table, or nullptr.
const AblationArm* findAblationArm(const std::string& name);

/// \brief The kind of the general setting's runs: "mixture".
inline const char* const kMixtureKind = "mixture";

/// \brief Every run of \p plan: settings x kinds x {uniform, screened} x seeds 1..seeds (the general
/// setting: kMixtureKind x {uniform, screened} x seeds), then, when plan.hasAblations(), the defaults' arms x
/// ablation kinds x seeds 1..ablationSeeds with screened replay, then, when plan.hasGeneralAblations(), the
/// general arms x seeds 1..ablationSeeds with screened replay.
std::vector<ExperimentRun> scheduleRuns(const ExperimentPlan& plan);

}  // namespace ompl_dqn::learning
