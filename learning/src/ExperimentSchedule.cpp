#include "ompl_dqn/learning/ExperimentSchedule.h"

#include <algorithm>

namespace ompl_dqn::learning {

namespace {
bool holds(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}
}  // namespace

std::string ExperimentRun::name() const {
  std::string s = setting;
  for (char& ch : s)
    if (ch == '=' || ch == '+') ch = '_';
  return s + "_" + kind + "_" + replay + "_s" + std::to_string(seed);
}

bool ExperimentPlan::hasAblations() const { return ablationSeeds > 0 && holds(settings, "defaults"); }

const std::vector<std::string>& ablationArms() {
  static const std::vector<std::string> arms{"key=code+action", "cap=2", "double-dqn=off",
                                             "no-progress-term"};
  return arms;
}

std::vector<ExperimentRun> scheduleRuns(const ExperimentPlan& plan) {
  std::vector<ExperimentRun> runs;
  for (const std::string& setting : plan.settings)
    for (const std::string& kind : plan.kinds)
      for (const char* replay : {"uniform", "screened"})
        for (int seed = 1; seed <= plan.seeds; ++seed)
          runs.push_back({setting, kind, replay, static_cast<std::uint64_t>(seed)});
  if (plan.hasAblations())
    for (const std::string& arm : ablationArms())
      for (const std::string& kind : plan.ablationKinds)
        if (holds(plan.kinds, kind))
          for (int seed = 1; seed <= plan.ablationSeeds; ++seed)
            runs.push_back({arm, kind, "screened", static_cast<std::uint64_t>(seed)});
  return runs;
}

}  // namespace ompl_dqn::learning
