#include "ompl_dqn/learning/ExperimentReport.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace ompl_dqn::learning {

double RunMetrics::get(const std::string& name) const {
  const auto it = metrics.find(name);
  return it == metrics.end() ? NAN : it->second;
}

const std::vector<std::string>& runMetricNames() {
  static const std::vector<std::string> names{"episodes",
                                              "steps",
                                              "wall_time_s",
                                              "eval_best",
                                              "loss_converged_episode",
                                              "eval_first_at_threshold",
                                              "eval_stays_at_threshold",
                                              "protocol_plain",
                                              "protocol_safeguards",
                                              "test_plain",
                                              "test_plain_length_ratio",
                                              "test_safeguards",
                                              "test_safeguards_length_ratio"};
  return names;
}

std::string runsCsv(const std::vector<RunMetrics>& runs) {
  std::ostringstream csv;
  csv << "run,setting,kind,replay,seed";
  for (const auto& k : runMetricNames()) csv << "," << k;
  csv << "\n";
  for (const RunMetrics& r : runs) {
    const ExperimentRun& s = r.run;
    csv << s.name() << "," << s.setting << "," << s.kind << "," << s.replay << "," << s.seed;
    for (const auto& k : runMetricNames()) csv << "," << std::setprecision(8) << r.get(k);
    csv << "\n";
  }
  return csv.str();
}

}  // namespace ompl_dqn::learning
