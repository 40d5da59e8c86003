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

bool ExperimentPlan::hasGeneralAblations() const { return ablationSeeds > 0 && holds(settings, "general"); }

const std::vector<AblationArm>& ablationArms() {
  static const std::vector<AblationArm> arms{
      {"key=code+action", [](TrainerConfig& c) { c.screening.key = ScreeningKey::CodeAndAction; }},
      {"cap=2", [](TrainerConfig& c) { c.screening.maxPerKey = 2; }},
      {"double-dqn=off", [](TrainerConfig& c) { c.agent.doubleDqn = false; }},
      {"no-progress-term", [](TrainerConfig& c) { c.mdp.progressTerm = false; }}};
  return arms;
}

const std::vector<AblationArm>& generalAblationArms() {
  static const std::vector<AblationArm> arms{
      {"regret-weight=0", [](TrainerConfig& c) { c.agent.regretWeight = 0.0; }},
      {"margin-loss", [](TrainerConfig& c) { c.agent.regretWeight = 0.0, c.agent.marginWeight = 10.0; }},
      {"label-visit-penalty=0", [](TrainerConfig& c) { c.agent.labelVisitPenalty = 0.0; }},
      {"window-prior=off", [](TrainerConfig& c) { c.encoder.windowPrior = false; }},
      {"canonical-frame=off", [](TrainerConfig& c) { c.encoder.canonicalFrame = false; }},
      {"visit-cap=1", [](TrainerConfig& c) { c.encoder.visitCap = 1; }},
      {"step-cost=0.01", [](TrainerConfig& c) { c.mdp.stepCost = 0.01; }},
      {"coarse-radius=2", [](TrainerConfig& c) { c.encoder.coarseRadius = 2; }},
      {"dueling=on", [](TrainerConfig& c) { c.agent.dueling = true; }}};
  return arms;
}

const AblationArm* findAblationArm(const std::string& name) {
  for (const auto* table : {&ablationArms(), &generalAblationArms()})
    for (const AblationArm& a : *table)
      if (a.name == name) return &a;
  return nullptr;
}

std::vector<ExperimentRun> scheduleRuns(const ExperimentPlan& plan) {
  std::vector<ExperimentRun> runs;
  for (const std::string& setting : plan.settings)
    for (const std::string& kind : setting == "general" ? std::vector<std::string>{kMixtureKind} : plan.kinds)
      for (const char* replay : {"uniform", "screened"})
        for (int seed = 1; seed <= plan.seeds; ++seed)
          runs.push_back({setting, kind, replay, static_cast<std::uint64_t>(seed)});
  if (plan.hasAblations())
    for (const AblationArm& arm : ablationArms())
      for (const std::string& kind : plan.ablationKinds)
        if (holds(plan.kinds, kind))
          for (int seed = 1; seed <= plan.ablationSeeds; ++seed)
            runs.push_back({arm.name, kind, "screened", static_cast<std::uint64_t>(seed)});
  if (plan.hasGeneralAblations())
    for (const AblationArm& arm : generalAblationArms())
      for (int seed = 1; seed <= plan.ablationSeeds; ++seed)
        runs.push_back({arm.name, kMixtureKind, "screened", static_cast<std::uint64_t>(seed)});
  return runs;
}

}  // namespace ompl_dqn::learning
