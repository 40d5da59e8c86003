#pragma once
/// \file ExperimentReport.h
/// \brief What each run of the paper's comparison measured, the per-run table (runs.csv) and the report
/// (RESULTS.md) written from those measurements.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/ExperimentSchedule.h"

namespace ompl_dqn::learning {

/// \brief The measurements of one trained run, by name (see runMetricNames()).
struct RunMetrics {
  ExperimentRun run;                      ///< Which run.
  std::map<std::string, double> metrics;  ///< Measurements by name.
  /// \brief The measurement \p name (NaN when it is missing).
  double get(const std::string& name) const;
};

/// \brief The measurements of a run, in the columns of runs.csv: episodes, steps, wall_time_s, eval_best,
/// loss_converged_episode, eval_first_at_threshold, eval_stays_at_threshold, protocol_plain,
/// protocol_safeguards, test_plain, test_plain_length_ratio, test_safeguards, test_safeguards_length_ratio.
const std::vector<std::string>& runMetricNames();

/// \brief The general setting's test figures, the further columns of runs.csv when it holds general runs:
/// complex_plain, complex_safeguards, simple_plain, simple_safeguards (the paper protocol's test maps), then
/// FAMILY_safeguards for every generated family (maps::allMapFamilies order).
const std::vector<std::string>& generalMetricNames();

/// \brief runs.csv: a header "run,setting,kind,replay,seed,METRIC..." and one row a run, in the order given,
/// values with 8 significant digits ("nan" when missing). The metrics are runMetricNames(), followed by
/// generalMetricNames() when a run is of kMixtureKind.
std::string runsCsv(const std::vector<RunMetrics>& runs);

/// \brief \p rate as a percentage with \p digits decimals ("–" when it is not finite).
std::string percent(double rate, int digits = 1);

/// \brief A map kind of the paper, with its reported success rates (20 maps, one run each) and the seeds of
/// its protocol and test maps.
struct MapKind {
  std::string name;               ///< "complex" or "simple".
  int obstacles{0};               ///< Obstacle cells of a 20 x 20 world.
  double paperUniform{0.0};       ///< The paper's DQN success.
  double paperScreened{0.0};      ///< The paper's improved DQN success.
  std::uint64_t protocolSeed{0};  ///< Seed of the paper's 20-map protocol.
  std::uint64_t testSeed{0};      ///< Seed of the unseen test maps.
};

/// \brief The paper's map kinds: complex (75 obstacles) and simple (40).
const std::vector<MapKind>& mapKinds();
/// \brief The kind named \p name, or nullptr.
const MapKind* findMapKind(const std::string& name);

/// \brief What the non-learned control, GridGreedy, does on a kind's protocol and test maps.
struct GreedyBaseline {
  PolicyOutcome protocolPlain, protocolSafe, testPlain, testSafe;
};
/// \brief GridGreedy on the first \p protocolMaps protocol maps and \p testMaps test maps of \p kind, plain
/// and with the planner's safeguards.
GreedyBaseline gridGreedyBaseline(const MapKind& kind, int protocolMaps, int testMaps);

/// \brief What the general setting's runs and the controls are tested on, on seeds training never uses:
/// the paper protocol's unseen test maps of both kinds (corner query) and generated maps of every family
/// (one query each over free space, familyTestQueries with kGeneralTestSeed).
struct GeneralTestSets {
  std::vector<maps::RandomWorld> complex;  ///< The complex kind's test maps (MapKind::testSeed).
  std::vector<maps::RandomWorld> simple;   ///< The simple kind's test maps.
  /// \brief (family name, its queries), in maps::allMapFamilies order.
  std::vector<std::pair<std::string, std::vector<maps::RandomWorld>>> families;
};

/// \brief The side of the general setting's family test maps, cells.
inline constexpr int kGeneralTestSide = 32;

/// \brief \p paperMaps test maps per kind and \p familyMaps queries per family at kGeneralTestSide.
GeneralTestSets generalTestSets(int paperMaps, int familyMaps);

/// \brief What \p policy does on \p sets, by generalMetricNames(): success plain greedy and with the
/// planner's safeguards on each kind, with safeguards on each family.
std::map<std::string, double> generalTestFigures(const TestedPolicy& policy, const GeneralTestSets& sets);

/// \brief The figures drawn for one setting and kind (file names relative to OUTPUT/reproduce; empty: none).
struct ReportFigures {
  std::string lossFigure;                ///< Figure 3 form: TD loss with a band over seeds.
  std::vector<std::string> pathFigures;  ///< Figures 4-11 form: paths of seed 1 on protocol maps.
};

/// \brief Everything RESULTS.md is written from.
struct ReportInput {
  std::string command;  ///< The command line that made the report.
  ExperimentPlan plan;  ///< Settings, kinds, seeds and ablations run.
  int protocolMaps{20};
  int testMaps{1000};
  int evalMaps{kPaperWorldsEvalMaps};               ///< Model selection of the paper-world settings: maps,
  int evalEvery{kPaperWorldsEvalEvery};             ///< every so many episodes.
  int generalEvalMaps{TrainerConfig{}.evalMaps};    ///< The general setting's: queries from the training
  int generalEvalEvery{TrainerConfig{}.evalEvery};  ///< mixture, every so many episodes.
  int familyMaps{300};                              ///< The general setting's queries per family.
  std::map<std::string, int> episodes;  ///< Training episodes of each setting (paper, ..., general).
  std::vector<RunMetrics> runs;         ///< The measured runs, in schedule order.
  std::map<std::string, GreedyBaseline> baselines;  ///< By kind.
  /// \brief The controls (controlPolicies()) on the general setting's test sets: (name, figures).
  std::vector<std::pair<std::string, std::map<std::string, double>>> generalControls;
  std::map<std::pair<std::string, std::string>, ReportFigures> figures;  ///< By (setting, kind).
  int jobs{1};                                                           ///< Runs trained at once.
  double invocationSeconds{0};                                           ///< Wall time of this invocation.
};

/// \brief RESULTS.md: the protocol and the settings (the defaults listed from describeConfig), one table a
/// setting (plain greedy and DQNPlanner success with 95 % intervals over seeds, the paired difference
/// screened - uniform, GridGreedy, the paper's numbers) followed by its figures; the general setting's one
/// table (each test figure per arm with 95 % intervals, the paired difference screened - uniform, the
/// controls); the defaults' ablation table when the plan has ablations, and the training time.
std::string resultsMarkdown(const ReportInput& input);

}  // namespace ompl_dqn::learning
