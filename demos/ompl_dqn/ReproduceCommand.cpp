// ompl_dqn reproduce: the paper's comparison (section 3) rerun with K seeds, evaluated on its 20-map protocol
// and on 1000 unseen maps, in the paper's setting and in the project's defaults; the general planner
// (TrainerConfig{}) and its ablations on the paper's test maps and the generated families; tables with
// intervals, Figure 3 (loss with a band over seeds), Figures 4-11 (paths of both replays) and RESULTS.md.

#include <algorithm>
#include <atomic>
#include <boost/crc.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "Cli.h"
#include "Figures.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/ExperimentReport.h"
#include "ompl_dqn/learning/ExperimentSchedule.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/Trainer.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Render.h"

namespace ompl_dqn::cli {

namespace {

namespace fs = std::filesystem;
using learning::Interval;

using Kind = learning::MapKind;

struct Options {
  int seeds{5};
  int episodes{0};       // every setting (0: each setting's own: TrainerConfig{}'s for general, else 6000)
  int paperEpisodes{0};  // paper setting (0: the same as episodes)
  int protocolMaps{20};
  int testMaps{1000};
  // Model selection (0: the setting's own: learning::kPaperWorldsEvalMaps / kPaperWorldsEvalEvery on the
  // paper's worlds, TrainerConfig{}'s, the shipped model's, for the general setting).
  int evalMaps{0};
  int evalEvery{0};
  int familyMaps{300};  // general setting: test queries per generated family
  int jobs{2};
  std::vector<std::string> kinds{"complex", "simple"};
  std::vector<std::string> settings{learning::ExperimentPlan{}.settings};
  int ablationSeeds{3};
  std::vector<std::string> ablationKinds{"complex"};
  std::string output{"results"};
  std::pair<std::size_t, std::size_t> shard{0, 1};
  bool sharded{false};
  bool quick{false};
};

using RunSpec = learning::ExperimentRun;

using RunResult = learning::RunMetrics;  // what one trained model did, as written to NAME.result

std::string joinedList(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& i : items) s += (s.empty() ? "" : ",") + i;
  return s;
}

std::string armNames(const std::vector<learning::AblationArm>& arms) {
  std::string s;
  for (const learning::AblationArm& a : arms) s += (s.empty() ? "" : ", ") + a.name;
  return s;
}

const Kind& kindOf(const std::string& name) {
  if (const Kind* k = learning::findMapKind(name)) return *k;
  throw UsageError("--kinds: unknown kind '" + name + "' (complex, simple)");
}

bool isGeneral(const RunSpec& r) { return r.kind == learning::kMixtureKind; }

// A run's training config: its setting's (the general setting and its arms: TrainerConfig{}, the shipped
// model's; the other settings: the paper's 20 x 20 worlds of the run's kind), then its arm's change.
learning::TrainerConfig configFor(const RunSpec& r, const Options& o, const fs::path& runs) {
  learning::TrainerConfig c = r.setting == "paper" ? learning::TrainerConfig::paper()
                              : isGeneral(r)       ? learning::TrainerConfig{}
                                                   : learning::TrainerConfig::paperWorlds();
  if (r.setting ==
      "curriculum") {  // the project's first defaults: free pairs, a curriculum, plain epsilon-greedy
    c.fixedCorners = false;
    c.curriculum = true;
    c.epsilon.safeShare = 0.0;
    c.epsilon.decaySteps = 50000;
    c.agent.targetSync = 500;
    c.learningRateEnd = 1.0;
  }
  if (const learning::AblationArm* arm = learning::findAblationArm(r.setting)) arm->vary(c);
  c.replay = r.replay;
  c.seed = r.seed;
  const int episodes = o.episodes > 0 ? o.episodes : c.episodes;
  c.episodes = r.setting == "paper" && o.paperEpisodes > 0 ? o.paperEpisodes : episodes;
  if (!isGeneral(r)) {
    // The paper trains and tests on one kind; the defaults train on up to the kind's obstacle count.
    const Kind& kind = kindOf(r.kind);
    c.maps.maxObstacles = kind.obstacles;
    c.maps.minObstacles = r.setting == "paper" || r.setting == "curriculum"
                              ? kind.obstacles
                              : std::min(c.maps.minObstacles, kind.obstacles);
    c.evalObstacles = kind.obstacles;
  }
  if (!isGeneral(r))
    c.evalMaps = learning::kPaperWorldsEvalMaps, c.evalEvery = learning::kPaperWorldsEvalEvery;
  if (o.evalMaps > 0) c.evalMaps = o.evalMaps;
  if (o.evalEvery > 0) c.evalEvery = o.evalEvery;
  c.checkpointEvery = std::max(1, c.episodes / 10);
  c.output = (runs / (r.name() + ".model")).string();
  return c;
}

// What a stored result depends on: the reproduce options and the run's whole training configuration.
std::string signature(const RunSpec& r, const Options& o, const fs::path& runs) {
  const learning::TrainerConfig c = configFor(r, o, runs);
  std::ostringstream s;
  s << "episodes=" << c.episodes << ";protocol=" << o.protocolMaps << ";test=" << o.testMaps
    << ";eval=" << c.evalMaps << "/" << c.evalEvery << ";replay=" << c.replay << ";seed=" << c.seed;
  if (isGeneral(r)) s << ";family=" << o.familyMaps << "@" << learning::kGeneralTestSide;
  // The whole training configuration (its CRC-32: the signature is one word), so that a run stored before a
  // default changed is trained again instead of reported under the new configuration.
  std::string config;
  for (const auto& [key, value] : learning::describeConfig(c)) config += key + "=" + value + "\n";
  boost::crc_32_type crc;
  crc.process_bytes(config.data(), config.size());
  s << ";config=" << std::hex << crc.checksum();
  return s.str();
}

// What a paper-world run does on its kind's protocol and test maps, and when its evaluations reached the
// paper's improved success.
std::map<std::string, double> kindFigures(const Kind& kind, const learning::TestedPolicy& policy,
                                          const Options& o, const std::vector<learning::EpisodeLog>& log) {
  const auto protocol = learning::protocolMaps(kind.obstacles, o.protocolMaps, kind.protocolSeed);
  const auto test = learning::protocolMaps(kind.obstacles, o.testMaps, kind.testSeed);
  const learning::RolloutOptions plain = learning::plainGreedy(), safe = learning::plannerSafeguards();
  const learning::PolicyOutcome tp = learning::evaluatePolicy(test, policy.score, plain);
  const learning::PolicyOutcome ts = learning::evaluatePolicy(test, policy.score, safe);
  const double threshold = kind.paperScreened;
  return {{"eval_first_at_threshold", static_cast<double>(learning::firstEvaluationAtLeast(log, threshold))},
          {"eval_stays_at_threshold", static_cast<double>(learning::evaluationStaysAtLeast(log, threshold))},
          {"protocol_plain", learning::evaluatePolicy(protocol, policy.score, plain).successRate()},
          {"protocol_safeguards", learning::evaluatePolicy(protocol, policy.score, safe).successRate()},
          {"test_plain", tp.successRate()},
          {"test_plain_length_ratio", tp.medianLengthRatio()},
          {"test_safeguards", ts.successRate()},
          {"test_safeguards_length_ratio", ts.medianLengthRatio()}};
}

// What a finished run reached on its test maps, for the progress line.
std::string progressLine(const RunSpec& spec, const RunResult& r, const Options& o) {
  std::ostringstream s;
  if (isGeneral(spec)) {
    s << "with safeguards " << learning::percent(r.get("complex_safeguards")) << " % complex, "
      << learning::percent(r.get("simple_safeguards")) << " % simple (" << o.testMaps << " maps each),";
    for (maps::MapFamily f : maps::allMapFamilies())
      s << " " << maps::mapFamilyName(f) << " "
        << learning::percent(r.get(maps::mapFamilyName(f) + "_safeguards")) << " %";
    s << " (" << o.familyMaps << " maps each)";
  } else {
    s << "plain greedy " << learning::percent(r.get("test_plain")) << " %, with safeguards "
      << learning::percent(r.get("test_safeguards")) << " % on " << o.testMaps << " test maps";
  }
  return s.str();
}

// Trains (or resumes) one run, evaluates it (a general run on \p general) and writes NAME.result
// atomically.
RunResult runOne(const RunSpec& spec, const Options& o, const fs::path& runs,
                 const learning::GeneralTestSets& general, std::mutex& printMutex) {
  const learning::TrainerConfig c = configFor(spec, o, runs);
  auto trainer = std::make_unique<learning::Trainer>(c);
  if (fs::exists(c.output + ".ckpt")) {
    try {
      trainer->resume();
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(printMutex);
      std::cerr << "  " << spec.name() << ": not resuming (" << e.what() << "); training from scratch\n";
      trainer = std::make_unique<learning::Trainer>(c);
    }
  }
  const int every = std::max(1, c.episodes / 4);
  trainer->run(&stopRequested(), [&](const learning::EpisodeLog& row, const learning::TrainerConfig& cfg) {
    if (row.episode % every != 0 || row.episode == cfg.episodes) return;
    std::lock_guard<std::mutex> lock(printMutex);
    std::cerr << "  " << spec.name() << ": episode " << row.episode << "/" << cfg.episodes << "\n";
  });
  RunResult res{spec, {}};
  if (stopRequested().load()) return res;
  const learning::Model model = learning::loadModel(c.output);
  const learning::ObservationEncoder encoder(model.encoder);
  const learning::DqnAgent agent(model.network, c.agent);
  const learning::TestedPolicy policy = learning::modelPolicy(spec.name(), agent, encoder);
  const auto& log = trainer->log();
  res.metrics = isGeneral(spec) ? learning::generalTestFigures(policy, general)
                                : kindFigures(kindOf(spec.kind), policy, o, log);
  res.metrics.insert(
      {{"episodes", static_cast<double>(log.size())},
       {"steps", static_cast<double>(trainer->environmentSteps())},
       {"wall_time_s", log.empty() ? 0.0 : log.back().wallTime},
       {"eval_best", std::stod(model.metadata.count("eval_success") ? model.metadata.at("eval_success")
                                                                    : std::string("nan"))},
       {"loss_converged_episode", static_cast<double>(learning::lossConvergenceEpisode(log))}});
  std::ostringstream text;
  text << std::setprecision(10) << "signature " << signature(spec, o, runs) << "\n";
  for (const auto& [k, v] : res.metrics) text << k << " " << v << "\n";
  maps::writeFileAtomically((runs / (spec.name() + ".result")).string(),
                            [&](std::ostream& out) { out << text.str(); });
  fs::remove(c.output + ".ckpt");      // the replay buffer inside makes it tens of MB; the run is complete
  fs::remove_all(c.output + ".maps");  // a general run's training pool, written as .bt
  return res;
}

// NAME.result, when it exists and was made with the same options.
bool loadResult(const RunSpec& spec, const Options& o, const fs::path& runs, RunResult& res) {
  std::ifstream in(runs / (spec.name() + ".result"));
  if (!in) return false;
  std::string key, sig;
  if (!(in >> key) || key != "signature" || !(in >> sig) || sig != signature(spec, o, runs)) return false;
  res = {spec, {}};
  double v;
  while (in >> key) {
    std::string value;
    in >> value;
    try {
      v = std::stod(value);
    } catch (const std::exception&) {
      v = NAN;
    }
    res.metrics[key] = v;
  }
  return true;
}

// Per-episode mean loss of a run's CSV log.
std::vector<double> lossCurve(const std::string& csv) {
  std::ifstream in(csv);
  std::vector<double> loss;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string field;
    for (int k = 0; k < 5 && std::getline(row, field, ','); ++k) {
    }
    try {
      loss.push_back(field.empty() ? NAN : std::stod(field));
    } catch (const std::exception&) {
      loss.push_back(NAN);
    }
  }
  return loss;
}

void figure3(const std::string& file, const std::string& title,
             const std::map<std::string, std::vector<std::vector<double>>>& curves) {
  Panel panel{"episode", "mean TD loss per episode (log)", {}, true};
  std::size_t colour = 0;
  for (const auto& [replay, runs] : curves) {
    std::size_t n = 0;
    for (const auto& c : runs) n = std::max(n, c.size());
    if (n == 0) continue;
    const std::size_t w = std::max<std::size_t>(1, n / 60);
    std::vector<std::vector<double>> smooth;
    for (const auto& c : runs) smooth.push_back(movingAverage(c, w));
    Series s{replay + " (" + std::to_string(runs.size()) + " seeds, 95 % band)",
             {},
             {},
             seriesColour(colour++),
             false,
             {},
             {}};
    for (std::size_t e = 0; e < n; ++e) {
      std::vector<double> at;
      for (const auto& c : smooth)
        if (e < c.size() && std::isfinite(c[e]) && c[e] > 0) at.push_back(c[e]);
      const Interval i = learning::meanInterval(at);
      s.x.push_back(static_cast<double>(e + 1));
      s.y.push_back(i.mean);
      s.low.push_back(i.n > 1 ? std::max(i.low, i.mean * 0.05) : NAN);
      s.high.push_back(i.n > 1 ? i.high : NAN);
    }
    panel.series.push_back(std::move(s));
  }
  writeLineChart(file, title, {panel});
}

std::vector<maps::WorldPoint> worldPath(const maps::OccupancyGrid& g, const std::vector<maps::Cell>& cells) {
  std::vector<maps::WorldPoint> p;
  for (const maps::Cell& c : cells) p.push_back(g.cellCenter(c));
  return p;
}

// Figures 4-11: one test map of the protocol with the plain greedy paths of both replays (seed = first).
std::vector<std::string> pathFigures(const Kind& kind, const std::string& setting, const Options& o,
                                     const fs::path& runs, const fs::path& figures, int count) {
  std::vector<std::string> written;
  const auto protocol =
      learning::protocolMaps(kind.obstacles, std::min(count, o.protocolMaps), kind.protocolSeed);
  std::map<std::string, std::vector<std::vector<maps::Cell>>> paths;
  for (const std::string replay : {"uniform", "screened"}) {
    const RunSpec spec{setting, kind.name, replay, 1};
    const std::string file = (runs / (spec.name() + ".model")).string();
    if (!fs::exists(file)) return written;
    const learning::Model m = learning::loadModel(file);
    const learning::ObservationEncoder enc(m.encoder);
    const learning::DqnAgent agent(m.network, learning::AgentConfig{});
    learning::evaluatePolicy(protocol, learning::networkScorer(agent, enc), learning::plainGreedy(),
                             &paths[replay]);
  }
  for (std::size_t i = 0; i < protocol.size(); ++i) {
    const maps::RandomWorld& w = protocol[i];
    maps::RenderOptions r;
    r.cellPixels = 18;
    r.start = w.start;
    r.goal = w.goal;
    r.title = kind.name + " test map " + std::to_string(i + 1) + ", " + setting + " setting";
    const maps::Colour colours[2] = {{0.9, 0.45, 0.0}, {0.1, 0.35, 0.85}};
    int k = 0;
    for (const std::string replay : {"uniform", "screened"}) {
      const auto& p = paths[replay][i];
      const bool reached = !p.empty() && p.back() == w.goal;
      r.paths.push_back({worldPath(w.grid, p), colours[k++], replay + (reached ? ": reached" : ": failed")});
    }
    const std::string name = "paths_" + setting + "_" + kind.name + "_" + std::to_string(i + 1) + ".png";
    maps::renderPng(w.grid, (figures / name).string(), r);
    written.push_back(name);
  }
  return written;
}

}  // namespace

int reproduceCommand(const std::vector<std::string>& args) {
  Options o;
  const learning::TrainerConfig d;
  po::options_description opts("Options");
  opts.add_options()(
      "output", po::value<std::string>()->default_value(o.output),
      "directory of RESULTS.md; figures and tables go to OUTPUT/reproduce, the trained runs to "
      "OUTPUT/reproduce/runs")("seeds", po::value<int>()->default_value(o.seeds),
                               "training seeds per arm (1..K, the same for both replays)")(
      "episodes", po::value<int>()->default_value(o.episodes),
      ("training episodes of every setting (the paper's: --paper-episodes; 0: each setting's own, " +
       std::to_string(learning::kPaperWorldsEpisodes) + " on the paper's worlds, the shipped model's " +
       std::to_string(d.episodes) + " for the general setting)")
          .c_str())("paper-episodes", po::value<int>()->default_value(0),
                    "training episodes of the paper setting (0: --episodes)")(
      "protocol-maps", po::value<int>()->default_value(o.protocolMaps), "maps of the paper's test protocol")(
      "test-maps", po::value<int>()->default_value(o.testMaps), "unseen solvable test maps per kind")(
      "eval-maps", po::value<int>()->default_value(o.evalMaps),
      ("evaluation maps during training, model selection (never the test maps; 0: the setting's own, " +
       std::to_string(learning::kPaperWorldsEvalMaps) + " on the paper's worlds, the shipped model's " +
       std::to_string(d.evalMaps) + " for the general setting)")
          .c_str())(
      "eval-every", po::value<int>()->default_value(o.evalEvery),
      ("episodes between evaluations (0: the setting's own, " +
       std::to_string(learning::kPaperWorldsEvalEvery) + " on the paper's worlds, the shipped model's " +
       std::to_string(d.evalEvery) + " for the general setting)")
          .c_str())("family-maps", po::value<int>()->default_value(o.familyMaps),
                    "general setting: test maps per generated family (32 x 32, one query each)")(
      "kinds", po::value<std::string>()->default_value("complex,simple"), "map kinds")(
      "settings", po::value<std::string>()->default_value(joinedList(o.settings)),
      "settings: paper (as written), curriculum (the project's first defaults: free start/goal pairs with a "
      "distance curriculum, plain epsilon-greedy), defaults (the paper-world DQN), general (the shipped "
      "general planner, TrainerConfig{}: trained on the map mixture, tested on both kinds and the generated "
      "families)")("ablation-seeds", po::value<int>()->default_value(o.ablationSeeds),
                   ("seeds of each ablation arm (screened replay): of the defaults on complex maps, " +
                    armNames(learning::ablationArms()) + "; of the general setting, " +
                    armNames(learning::generalAblationArms()) + " (0: no ablations)")
                       .c_str())(
      "jobs",
      po::value<int>()->default_value(static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))),
      "runs trained at once")(
      "shard", po::value<std::string>(),
      "i/n: train and evaluate only runs i, i+n, ... (no report; run once more without "
      "--shard to collect)")("quick", po::bool_switch(),
                             "a reduced run for smoke tests: 2 seeds, 300 episodes, 100 test maps, 50 "
                             "family maps, settings paper,curriculum,defaults");
  po::variables_map vm;
  if (!parse("reproduce",
             "[--output DIR] [--seeds K] [--settings LIST] [--ablation-seeds N] [--quick] [--shard i/n]",
             opts, {}, args, vm))
    return 0;
  o.output = vm["output"].as<std::string>();
  o.seeds = vm["seeds"].as<int>();
  o.episodes = vm["episodes"].as<int>();
  o.paperEpisodes = vm["paper-episodes"].as<int>();
  o.protocolMaps = vm["protocol-maps"].as<int>();
  o.testMaps = vm["test-maps"].as<int>();
  o.evalMaps = vm["eval-maps"].as<int>();
  o.evalEvery = vm["eval-every"].as<int>();
  o.familyMaps = vm["family-maps"].as<int>();
  o.jobs = vm["jobs"].as<int>();
  o.ablationSeeds = vm["ablation-seeds"].as<int>();
  if (o.ablationSeeds < 0) throw UsageError("--ablation-seeds must be >= 0");
  o.kinds = splitCommaList(vm["kinds"].as<std::string>());
  o.settings = splitCommaList(vm["settings"].as<std::string>());
  o.quick = vm["quick"].as<bool>();
  if (o.quick) {
    const auto given = [&](const char* k) { return !vm[k].defaulted(); };
    if (!given("seeds")) o.seeds = 2;
    if (!given("episodes")) o.episodes = 300;
    if (!given("test-maps")) o.testMaps = 100;
    if (!given("eval-maps")) o.evalMaps = 20;
    if (!given("eval-every")) o.evalEvery = 50;
    if (!given("ablation-seeds")) o.ablationSeeds = 1;
    if (!given("family-maps")) o.familyMaps = 50;
    // The general setting trains on the map mixture (minutes a run): only when asked for.
    if (!given("settings")) o.settings = {"paper", "curriculum", "defaults"};
  }
  if (vm.count("shard")) o.shard = parseShard(vm["shard"].as<std::string>()), o.sharded = true;
  if (o.seeds < 1 || o.seeds > 1000) throw UsageError("--seeds must be in [1, 1000]");
  const std::string maxEpisodes = std::to_string(learning::kMaxEpisodes);
  if (o.episodes < 0 || o.episodes > learning::kMaxEpisodes)
    throw UsageError("--episodes must be in [0, " + maxEpisodes + "] (0: each setting's own)");
  if (o.paperEpisodes < 0 || o.paperEpisodes > learning::kMaxEpisodes)
    throw UsageError("--paper-episodes must be in [0, " + maxEpisodes + "] (0: --episodes)");
  if (o.protocolMaps < 1 || o.testMaps < 1) throw UsageError("--protocol-maps and --test-maps must be >= 1");
  if (o.protocolMaps > 100000 || o.testMaps > 100000)
    throw UsageError("--protocol-maps and --test-maps must be at most 100000");
  if (o.familyMaps < 1 || o.familyMaps > 100000) throw UsageError("--family-maps must be in [1, 100000]");
  if (o.evalMaps < 0 || o.evalEvery < 0)
    throw UsageError("--eval-maps and --eval-every must be >= 0 (0: the setting's own)");
  if (o.evalMaps > 10000 || o.evalEvery > 100000000)
    throw UsageError("--eval-maps must be at most 10000 and --eval-every at most 100000000");
  if (o.jobs < 1) throw UsageError("--jobs must be at least 1");
  if (o.kinds.empty()) throw UsageError("--kinds: name at least one kind");
  for (const std::string& k : o.kinds) kindOf(k);
  if (o.settings.empty()) throw UsageError("--settings: name at least one setting");
  for (const std::string& s : o.settings)
    if (s != "paper" && s != "curriculum" && s != "defaults" && s != "general")
      throw UsageError("--settings: unknown setting '" + s + "' (paper, curriculum, defaults, general)");

  const fs::path out = o.output, figures = out / "reproduce", runs = figures / "runs";
  fs::create_directories(runs);

  // Every run: settings x kinds x replays x seeds, then the ablation arms (of the settings read above).
  learning::ExperimentPlan plan;
  plan.settings = o.settings;
  plan.kinds = o.kinds;
  plan.seeds = o.seeds;
  plan.ablationSeeds = o.ablationSeeds;
  plan.ablationKinds = o.ablationKinds;
  const std::vector<RunSpec> specs = learning::scheduleRuns(plan);
  for (const RunSpec& s : specs) configFor(s, o, runs).validate();
  const bool general = std::find(o.settings.begin(), o.settings.end(), "general") != o.settings.end();
  // The general setting's test maps, shared (read only) by its runs and the controls.
  const learning::GeneralTestSets generalTests =
      general ? learning::generalTestSets(o.testMaps, o.familyMaps) : learning::GeneralTestSets{};

  std::vector<RunResult> results(specs.size());
  std::vector<char> have(specs.size(), 0);
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    if (loadResult(specs[i], o, runs, results[i])) {
      have[i] = 1;
    } else if (i % o.shard.second == o.shard.first) {
      todo.push_back(i);
    }
  }
  std::cerr << "reproduce: " << specs.size() << " runs, " << (specs.size() - todo.size())
            << " already done or in other shards, " << todo.size() << " to train with " << o.jobs
            << " at a time\n";
  installStopHandlers();
  std::mutex printMutex;
  std::atomic<std::size_t> next{0}, done{0};
  std::vector<std::string> errors;
  const auto t0 = std::chrono::steady_clock::now();
  const auto worker = [&] {
    for (std::size_t k; (k = next++) < todo.size() && !stopRequested().load();) {
      const std::size_t i = todo[k];
      try {
        results[i] = runOne(specs[i], o, runs, generalTests, printMutex);
        if (stopRequested().load()) break;
        have[i] = 1;
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::lock_guard<std::mutex> lock(printMutex);
        const std::size_t n = ++done;
        std::cerr << "[" << n << "/" << todo.size() << "] " << specs[i].name() << ": "
                  << progressLine(specs[i], results[i], o) << " (" << std::fixed << std::setprecision(0)
                  << results[i].get("wall_time_s") << " s; ETA " << elapsed / n * (todo.size() - n) / 60.0
                  << " min)\n";
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(printMutex);
        errors.push_back(specs[i].name() + ": " + e.what());
        std::cerr << "  " << specs[i].name() << " failed: " << e.what() << "\n";
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(o.jobs, static_cast<int>(todo.size())); ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (stopRequested().load()) {
    std::cerr
        << "reproduce: interrupted; finished runs are kept, unfinished ones resume from their checkpoints\n";
    return 130;
  }
  if (!errors.empty())
    throw std::runtime_error(std::to_string(errors.size()) + " run(s) failed, first: " + errors[0]);
  if (o.sharded) {
    std::cerr << "reproduce: shard " << o.shard.first << "/" << o.shard.second
              << " done; run without --shard to write the report\n";
    return 0;
  }

  // Figures, then the report.
  learning::ReportInput report;
  report.command = commandLine("reproduce", args);
  report.plan = plan;
  report.protocolMaps = o.protocolMaps;
  report.testMaps = o.testMaps;
  report.familyMaps = o.familyMaps;
  for (const std::string setting : {"paper", "curriculum", "defaults"})
    report.episodes[setting] = configFor({setting, "complex", "uniform", 1}, o, runs).episodes;
  const learning::TrainerConfig paperWorlds = configFor({"defaults", "complex", "uniform", 1}, o, runs);
  const learning::TrainerConfig mixture =
      configFor({"general", learning::kMixtureKind, "uniform", 1}, o, runs);
  report.episodes["general"] = mixture.episodes;
  report.evalMaps = paperWorlds.evalMaps;
  report.evalEvery = paperWorlds.evalEvery;
  report.generalEvalMaps = mixture.evalMaps;
  report.generalEvalEvery = mixture.evalEvery;
  for (std::size_t i = 0; i < specs.size(); ++i)
    if (have[i]) report.runs.push_back(results[i]);
  for (const std::string& kn : o.kinds)
    report.baselines[kn] = learning::gridGreedyBaseline(kindOf(kn), o.protocolMaps, o.testMaps);
  if (general)
    for (const learning::TestedPolicy& control : learning::controlPolicies())
      report.generalControls.emplace_back(control.name, learning::generalTestFigures(control, generalTests));
  for (const std::string& setting : o.settings)
    for (const std::string& kn :
         setting == "general" ? std::vector<std::string>{learning::kMixtureKind} : o.kinds) {
      learning::ReportFigures& f = report.figures[{setting, kn}];
      std::map<std::string, std::vector<std::vector<double>>> curves;
      for (const RunResult& r : report.runs)
        if (r.run.setting == setting && r.run.kind == kn)
          curves[r.run.replay].push_back(lossCurve((runs / (r.run.name() + ".model.csv")).string()));
      if (!curves.empty()) {
        f.lossFigure = "figure3_" + setting + "_" + kn + ".png";
        figure3((figures / f.lossFigure).string(),
                "Figure 3 form: TD loss, " + kn + " maps, " + setting + " setting", curves);
      }
      if (setting != "general") f.pathFigures = pathFigures(kindOf(kn), setting, o, runs, figures, 4);
    }
  report.jobs = o.jobs;
  report.invocationSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string csv = learning::runsCsv(report.runs);
  const std::string md = learning::resultsMarkdown(report);
  maps::writeFileAtomically((figures / "runs.csv").string(), [&](std::ostream& f) { f << csv; });
  maps::writeFileAtomically((out / "RESULTS.md").string(), [&](std::ostream& f) { f << md; });
  std::cout << "wrote " << (out / "RESULTS.md").string() << ", " << (figures / "runs.csv").string()
            << " and the figures in " << figures.string() << "\n";
  return 0;
}

}  // namespace ompl_dqn::cli
