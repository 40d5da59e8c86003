#include "ompl_dqn/learning/ExperimentReport.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/learning/TrainerConfig.h"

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

const std::vector<std::string>& generalMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v{"complex_plain", "complex_safeguards", "simple_plain", "simple_safeguards"};
    for (maps::MapFamily f : maps::allMapFamilies()) v.push_back(maps::mapFamilyName(f) + "_safeguards");
    return v;
  }();
  return names;
}

std::string runsCsv(const std::vector<RunMetrics>& runs) {
  std::vector<std::string> columns = runMetricNames();
  if (std::any_of(runs.begin(), runs.end(), [](const RunMetrics& r) { return r.run.kind == kMixtureKind; }))
    columns.insert(columns.end(), generalMetricNames().begin(), generalMetricNames().end());
  std::ostringstream csv;
  csv << "run,setting,kind,replay,seed";
  for (const auto& k : columns) csv << "," << k;
  csv << "\n";
  for (const RunMetrics& r : runs) {
    const ExperimentRun& s = r.run;
    csv << s.name() << "," << s.setting << "," << s.kind << "," << s.replay << "," << s.seed;
    for (const auto& k : columns) csv << "," << std::setprecision(8) << r.get(k);
    csv << "\n";
  }
  return csv.str();
}

const std::vector<MapKind>& mapKinds() {
  static const std::vector<MapKind> kinds{{"complex", 75, 0.55, 0.70, 20211, 9000001},
                                          {"simple", 40, 0.75, 0.90, 20212, 9000002}};
  return kinds;
}

const MapKind* findMapKind(const std::string& name) {
  for (const MapKind& k : mapKinds())
    if (k.name == name) return &k;
  return nullptr;
}

GreedyBaseline gridGreedyBaseline(const MapKind& kind, int protocolMaps, int testMaps) {
  const auto protocol = learning::protocolMaps(kind.obstacles, protocolMaps, kind.protocolSeed);
  const auto test = learning::protocolMaps(kind.obstacles, testMaps, kind.testSeed);
  const ActionScorer g = greedyDistanceScores;
  return {evaluatePolicy(protocol, g, plainGreedy()), evaluatePolicy(protocol, g, plannerSafeguards()),
          evaluatePolicy(test, g, plainGreedy()), evaluatePolicy(test, g, plannerSafeguards())};
}

GeneralTestSets generalTestSets(int paperMaps, int familyMaps) {
  const MapKind& complex = *findMapKind("complex");
  const MapKind& simple = *findMapKind("simple");
  GeneralTestSets sets{protocolMaps(complex.obstacles, paperMaps, complex.testSeed),
                       protocolMaps(simple.obstacles, paperMaps, simple.testSeed),
                       {}};
  for (maps::MapFamily f : maps::allMapFamilies())
    sets.families.emplace_back(maps::mapFamilyName(f), familyTestQueries(f, kGeneralTestSide, familyMaps));
  return sets;
}

std::map<std::string, double> generalTestFigures(const TestedPolicy& policy, const GeneralTestSets& sets) {
  const RolloutOptions plain = policy.with(plainGreedy()), safe = policy.with(plannerSafeguards());
  std::map<std::string, double> figures;
  for (const auto& [kind, worlds] :
       {std::pair{"complex", &sets.complex}, std::pair{"simple", &sets.simple}}) {
    figures[std::string(kind) + "_plain"] = evaluatePolicy(*worlds, policy.score, plain).successRate();
    figures[std::string(kind) + "_safeguards"] = evaluatePolicy(*worlds, policy.score, safe).successRate();
  }
  for (const auto& [family, worlds] : sets.families)
    figures[family + "_safeguards"] = evaluatePolicy(worlds, policy.score, safe).successRate();
  return figures;
}

std::string percent(double rate, int digits) {
  if (!std::isfinite(rate)) return "–";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << 100.0 * rate;
  return s.str();
}

namespace {

using Runs = std::vector<const RunMetrics*>;

std::string withInterval(const Interval& i, bool asPercent = true, int digits = 1) {
  if (i.n == 0 || !std::isfinite(i.mean)) return "–";
  std::ostringstream s;
  const auto f = [&](double x) {
    std::ostringstream t;
    t << std::fixed << std::setprecision(digits) << (asPercent ? 100.0 * x : x);
    return t.str();
  };
  s << f(i.mean);
  if (i.n > 1) s << " [" << f(i.low) << ", " << f(i.high) << "]";
  return s.str();
}

// The interval clipped to the values the metric can take (a rate lies in [0, 1], a length ratio is >= 1):
// with few seeds Student's t reaches past them.
Interval clipped(Interval i, double lo, double hi) {
  i.low = std::max(i.low, lo);
  i.high = std::min(i.high, hi);
  return i;
}

Interval over(const Runs& rs, const std::string& key, double lo = 0.0, double hi = 1.0) {
  std::vector<double> v;
  for (const RunMetrics* r : rs) v.push_back(r->get(key));
  return clipped(meanInterval(v), lo, hi);
}

// Paired differences screened - uniform over the seeds both have.
Interval pairedDifference(const Runs& screened, const Runs& uniform, const std::string& key) {
  std::vector<double> d;
  for (const RunMetrics* s : screened)
    for (const RunMetrics* u : uniform)
      if (s->run.seed == u->run.seed) d.push_back(s->get(key) - u->get(key));
  return clipped(meanInterval(d), -1.0, 1.0);
}

// Mean [interval] of an episode metric over the seeds that reached it, and how many never did.
std::string episodeCell(const Runs& rs, const std::string& key) {
  std::vector<double> reached;
  int never = 0;
  for (const RunMetrics* r : rs) {
    const double e = r->get(key);
    if (e > 0)
      reached.push_back(e);
    else
      ++never;
  }
  std::ostringstream s;
  s << withInterval(clipped(meanInterval(reached), 0.0, INFINITY), false, 0);
  if (never > 0) s << " (" << never << " never)";
  return s.str();
}

// The defaults' settings as `key`=value, from describeConfig (without the seed and output of one run).
std::string describeDefaults() {
  std::ostringstream s;
  for (const auto& [k, v] : describeConfig(TrainerConfig::paperWorlds()))
    if (k != "seed" && k != "output") s << (s.tellp() > 0 ? ", " : "") << "`" << k << "`=" << v;
  return s.str();
}

// The options of \p config that differ from \p base, as `key`=value.
std::string describeDifference(const TrainerConfig& config, const TrainerConfig& base) {
  const auto from = describeConfig(base);
  std::ostringstream s;
  for (const auto& kv : describeConfig(config))
    if (std::find(from.begin(), from.end(), kv) == from.end())
      s << (s.tellp() > 0 ? ", " : "") << "`" << kv.first << "`=" << kv.second;
  return s.str();
}

int episodesOf(const ReportInput& in, const std::string& setting) {
  const auto it = in.episodes.find(setting);
  return it == in.episodes.end() ? 0 : it->second;
}

void writeIntroduction(std::ostream& md, const ReportInput& in) {
  const TrainerConfig d;
  const std::vector<MapKind>& kinds = mapKinds();
  md << "# The paper's experiment, rerun\n\n"
     << "Made by `" << in.command << "` (`scripts/run_reproduce.sh` runs the default). Every number below "
     << "comes from that command; nothing here is typed by hand. Per-run figures: "
     << "[`reproduce/runs.csv`](reproduce/runs.csv).\n\n"
     << "- **Protocol.** Test maps are 20 x 20 random worlds with 75 (complex) or 40 (simple) obstacle "
        "cells, "
        "start top-left, goal bottom-right, solvable only (as in the paper's figures). \"20 maps\" is the "
        "paper's protocol ("
     << in.protocolMaps << " maps, seed " << kinds[0].protocolSeed << "/" << kinds[1].protocolSeed << "); \""
     << in.testMaps << " maps\" are unseen maps from seeds " << kinds[0].testSeed << "/" << kinds[1].testSeed
     << ". Training draws its maps from the run's seed (1.." << in.plan.seeds << ")";
  const auto& settings = in.plan.settings;
  const bool paperWorlds =
      std::any_of(settings.begin(), settings.end(), [](const std::string& s) { return s != "general"; });
  if (paperWorlds)
    md << ", and the paper-world settings choose the kept network on " << in.evalMaps
       << " evaluation maps (seed " << d.evalSeed << ", every " << in.evalEvery
       << " episodes): never on the test maps (the general setting's selection is in its section)";
  md << ".\n"
     << "- **Policies.** *Plain greedy* is the paper's metric: argmax Q at every step, no safeguard; a "
        "collision or "
        "the step limit (4 (W + H) = 160 steps) is a failure. *DQNPlanner* is the same network with the "
        "planner's "
        "default safeguards (mask colliding moves, avoid revisits, no fallback search). *GridGreedy* is the "
        "non-learned control (move to the free neighbour nearest the goal) under the same safeguards.\n"
     << "- **Intervals** are 95 % Student-t intervals over the seeds (mean [low, high]); the difference "
        "screened - uniform is paired by seed.\n"
     << "- **Convergence.** *Loss converges*: the first episode from which the 100-episode moving average of "
        "the TD loss stays within +-25 % of its final level (the mean of the last tenth of the episodes). "
        "*Evaluation at paper's improved*: the first greedy evaluation (on the evaluation maps, of the kind) "
        "at "
        "or above the paper's improved success (70 % complex, 90 % simple), and the evaluation from which "
        "every later one stays there; \"never\" counts seeds that did not get there.\n";
  if (!paperWorlds) {
    md << "\n";  // the general setting describes itself in its section
    return;
  }
  md << "- **Settings.** *paper*: the paper as written (fixed corners, reward (1) alone, squared loss, no "
        "Double DQN, plain epsilon-greedy, one-step targets), "
     << episodesOf(in, "paper")
     << " episodes. *curriculum*: the project's first defaults (start/goal pairs drawn over free space with "
        "a distance curriculum, plain epsilon-greedy decaying over 50,000 steps, target sync 500, constant "
        "learning rate), on the kind's maps only, "
     << episodesOf(in, "curriculum")
     << " episodes: the setting where screening was seen to help. *defaults*: the project's defaults, "
     << episodesOf(in, "defaults") << " episodes, with training worlds of " << d.maps.minObstacles
     << " up to the kind's obstacle count. All defaults (recorded in every model file too): "
     << describeDefaults() << ".\n\n";
}

// The general setting: one table, a row per (arm, replay) with each test figure over seeds, the paired
// difference screened - uniform, and the controls' figures on the same maps.
void writeGeneralSection(std::ostream& md, const ReportInput& in) {
  const auto select = [&](const std::string& setting, const std::string& replay) {
    Runs v;
    for (const RunMetrics& r : in.runs)
      if (r.run.setting == setting && r.run.kind == kMixtureKind && r.run.replay == replay) v.push_back(&r);
    return v;
  };
  const TrainerConfig general;
  const std::vector<std::string>& figures = generalMetricNames();
  md << "## Setting: general\n\n"
     << "The project's general planner: `TrainerConfig{}`, the configuration of the shipped model (`ompl_dqn "
        "train` without options), "
     << episodesOf(in, "general") << " episodes, seeds 1.." << in.plan.seeds
     << ", both replays. It differs from the defaults setting in "
     << describeDifference(general, TrainerConfig::paperWorlds()) << ". The kept network is chosen on "
     << in.generalEvalMaps << " validation queries from the training mixture (seed " << general.evalSeed
     << ", every " << in.generalEvalEvery << " episodes), never on a test map. ";
  if (in.plan.hasGeneralAblations()) {
    md << "Each arm (screened replay, " << in.plan.ablationSeeds << " seeds) changes one thing:";
    for (const AblationArm& arm : generalAblationArms()) {
      TrainerConfig c = general;
      arm.vary(c);
      md << (&arm == &generalAblationArms().front() ? " *" : "; *") << arm.name
         << "*: " << describeDifference(c, general);
    }
    md << ". ";
  }
  md << "Tests: the paper protocol's " << in.testMaps
     << " unseen test maps per kind (corner query; plain greedy "
     << "and with the planner's safeguards) and " << in.familyMaps << " maps of every generated family at "
     << kGeneralTestSide << " x " << kGeneralTestSide << " (seed " << kGeneralTestSeed
     << ", one query each over free space at least " << kGeneralTestSide / 4
     << " cells apart, with safeguards). The controls are deterministic: one figure each.\n\n";
  md << "| Arm | Replay | Complex, plain (%) | Complex, safeguards (%) | Simple, plain (%) | Simple, "
        "safeguards "
        "(%) |";
  for (std::size_t k = 4; k < figures.size(); ++k)
    md << " " << figures[k].substr(0, figures[k].find('_')) << " " << kGeneralTestSide
       << "², safeguards (%) |";
  md << " Best validation success (%) | Training time (s) |\n|";
  for (std::size_t k = 0; k < figures.size() + 4; ++k) md << "---|";
  md << "\n";
  const auto row = [&](const std::string& arm, const std::string& replay) {
    const Runs rs = select(arm, replay);
    if (rs.empty()) return;
    md << "| " << arm << " | " << replay << " (" << rs.size() << " seeds) |";
    for (const std::string& f : figures) md << " " << withInterval(over(rs, f)) << " |";
    md << " " << withInterval(over(rs, "eval_best")) << " | "
       << withInterval(over(rs, "wall_time_s", 0.0, INFINITY), false, 0) << " |\n";
  };
  row("general", "uniform");
  row("general", "screened");
  const Runs s = select("general", "screened"), u = select("general", "uniform");
  if (!s.empty() && !u.empty()) {
    md << "| general | **screened - uniform** (paired) |";
    for (const std::string& f : figures) md << " " << withInterval(pairedDifference(s, u, f)) << " |";
    md << " " << withInterval(pairedDifference(s, u, "eval_best")) << " | |\n";
  }
  for (const AblationArm& arm : generalAblationArms()) row(arm.name, "screened");
  for (const auto& [name, values] : in.generalControls) {
    md << "| " << name << " | (no learning) |";
    for (const std::string& f : figures) {
      const auto it = values.find(f);
      md << " " << percent(it == values.end() ? NAN : it->second) << " |";
    }
    md << " | |\n";
  }
  md << "\n";
  const auto f = in.figures.find({"general", kMixtureKind});
  if (f != in.figures.end() && !f->second.lossFigure.empty())
    md << "![Figure 3 form, general](reproduce/" << f->second.lossFigure << ")\n\n";
}

}  // namespace

std::string resultsMarkdown(const ReportInput& in) {
  const auto select = [&](const std::string& setting, const std::string& kind, const std::string& replay) {
    Runs v;
    for (const RunMetrics& r : in.runs)
      if (r.run.setting == setting && r.run.kind == kind && r.run.replay == replay) v.push_back(&r);
    return v;
  };
  const auto figuresOf = [&](const std::string& setting, const std::string& kind) {
    const auto it = in.figures.find({setting, kind});
    return it == in.figures.end() ? ReportFigures{} : it->second;
  };
  std::ostringstream md;
  writeIntroduction(md, in);
  for (const std::string& setting : in.plan.settings) {
    if (setting == "general") {
      writeGeneralSection(md, in);
      continue;
    }
    md << "## Setting: " << setting << "\n\n";
    md << "| Kind | Replay | Plain greedy, " << in.protocolMaps << " maps (%) | Plain greedy, " << in.testMaps
       << " maps (%) | DQNPlanner, " << in.testMaps
       << " maps (%) | Median length / optimal (DQNPlanner) | "
          "Loss converges (episode) | Best evaluation success (%) | Evaluation at paper's improved: first / "
          "stays from (episode) | Training time (s) | Paper, 20 maps (%) |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& kn : in.plan.kinds) {
      const MapKind* kind = findMapKind(kn);
      if (kind == nullptr) throw std::invalid_argument("unknown map kind '" + kn + "'");
      for (const std::string replay : {"uniform", "screened"}) {
        const auto rs = select(setting, kn, replay);
        if (rs.empty()) continue;
        md << "| " << kn << " | " << replay << " (" << rs.size() << " seeds) | "
           << withInterval(over(rs, "protocol_plain")) << " | " << withInterval(over(rs, "test_plain"))
           << " | " << withInterval(over(rs, "test_safeguards")) << " | "
           << withInterval(over(rs, "test_safeguards_length_ratio", 1.0, INFINITY), false, 3) << " | "
           << withInterval(over(rs, "loss_converged_episode", 0.0, INFINITY), false, 0) << " | "
           << withInterval(over(rs, "eval_best")) << " | " << episodeCell(rs, "eval_first_at_threshold")
           << " / " << episodeCell(rs, "eval_stays_at_threshold") << " | "
           << withInterval(over(rs, "wall_time_s", 0.0, INFINITY), false, 0) << " | "
           << percent(replay == std::string("uniform") ? kind->paperUniform : kind->paperScreened, 0)
           << " |\n";
      }
      const auto s = select(setting, kn, "screened"), u = select(setting, kn, "uniform");
      if (!s.empty() && !u.empty())
        md << "| " << kn << " | **screened - uniform** (paired) | "
           << withInterval(pairedDifference(s, u, "protocol_plain")) << " | "
           << withInterval(pairedDifference(s, u, "test_plain")) << " | "
           << withInterval(pairedDifference(s, u, "test_safeguards")) << " | | | | | | "
           << percent(kind->paperScreened - kind->paperUniform, 0) << " |\n";
      const auto g = in.baselines.find(kn);
      if (g != in.baselines.end())
        md << "| " << kn << " | GridGreedy (no learning) | " << percent(g->second.protocolPlain.successRate())
           << " | " << percent(g->second.testPlain.successRate()) << " | "
           << percent(g->second.testSafe.successRate()) << " | " << std::fixed << std::setprecision(3)
           << g->second.testSafe.medianLengthRatio() << " | | | | | |\n";
    }
    md << "\n";
    for (const std::string& kn : in.plan.kinds) {
      const std::string name = figuresOf(setting, kn).lossFigure;
      if (!name.empty()) md << "![Figure 3, " << kn << ", " << setting << "](reproduce/" << name << ")\n";
    }
    md << "\n";
    for (const std::string& kn : in.plan.kinds) {
      const std::vector<std::string> names = figuresOf(setting, kn).pathFigures;
      if (names.empty()) continue;
      md << "Plain greedy paths of seed 1 on the first " << names.size() << " " << kn
         << " test maps (Figures 4-11 form; the paper draws only successes, these show both):\n\n";
      for (const std::string& n : names) md << "<img src=\"reproduce/" << n << "\" width=\"240\"> ";
      md << "\n\n";
    }
  }
  if (in.plan.hasAblations()) {
    md << "## Ablations of the defaults (screened replay)\n\n| Kind | Arm | Plain greedy, " << in.testMaps
       << " maps (%) | DQNPlanner, " << in.testMaps
       << " maps (%) | Median length / optimal | Training time (s) |\n|---|---|---|---|---|---|\n";
    std::vector<std::string> arms{"defaults"};
    for (const AblationArm& arm : ablationArms()) arms.push_back(arm.name);
    for (const std::string& kn : in.plan.ablationKinds)
      for (const std::string& arm : arms) {
        const auto rs = select(arm, kn, "screened");
        if (rs.empty()) continue;
        md << "| " << kn << " | " << arm << " (" << rs.size() << " seeds) | "
           << withInterval(over(rs, "test_plain")) << " | " << withInterval(over(rs, "test_safeguards"))
           << " | " << withInterval(over(rs, "test_safeguards_length_ratio", 1.0, INFINITY), false, 3)
           << " | " << withInterval(over(rs, "wall_time_s", 0.0, INFINITY), false, 0) << " |\n";
      }
    md << "\n";
  }
  double training = 0.0;
  for (const RunMetrics& r : in.runs) training += r.get("wall_time_s");
  md << "Training the " << in.runs.size() << " runs took " << std::fixed << std::setprecision(1)
     << training / 60.0 << " minutes of training time in all (each run on one core, " << in.jobs
     << " at a time). This invocation took " << in.invocationSeconds / 60.0
     << " minutes; runs already on disk (`reproduce/runs/`) are reused, not retrained.\n";
  return md.str();
}

}  // namespace ompl_dqn::learning
