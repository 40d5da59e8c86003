#pragma once
/// \file ExperimentReport.h
/// \brief What each run of the paper's comparison measured, and the per-run table (runs.csv) of the report.

#include <map>
#include <string>
#include <vector>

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

/// \brief runs.csv: a header "run,setting,kind,replay,seed,METRIC..." and one row a run, in the order given,
/// values with 8 significant digits ("nan" when missing).
std::string runsCsv(const std::vector<RunMetrics>& runs);

}  // namespace ompl_dqn::learning
