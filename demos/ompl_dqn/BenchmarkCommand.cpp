// ompl_dqn benchmark: one OMPL Benchmark experiment over a map set, its log, database, summary and figures.

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <set>
#include <sstream>

#include "Cli.h"
#include "DefaultModel.h"
#include "Figures.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/MovingAI.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/plugin/GridBenchmark.h"
#include "ompl_dqn/plugin/PlannerFactory.h"
#include "ompl_dqn/plugin/SamplingSeed.h"

namespace ompl_dqn::cli {

namespace {

// The option ranges (stated in --help): a benchmark's work and memory are bounded before it starts.
constexpr long long kMaxPairs = 100000;
constexpr long long kMaxWorlds = 100000;
constexpr long long kMaxWorldSide = 2000;
constexpr long long kMaxWorldCells = 100000000;  // all random worlds together
constexpr long long kMaxRunsPerQuery = 100000;
constexpr double kMaxRuns = 1e8;            // planners x queries x runs
constexpr const char* kDefaultDqn = "DQN";  // the planner name of the default model
constexpr double kProgressEvery = 5.0;      // seconds between two progress lines on stderr

// Random start/goal pairs on free cells, connected, at least minDistance cells apart (optimal length).
std::vector<plugin::GridQuery> randomPairs(const std::shared_ptr<const maps::OccupancyGrid>& grid,
                                           std::size_t count, double minDistance, maps::Rng& rng) {
  std::vector<std::size_t> free;
  for (std::size_t i = 0; i < grid->size(); ++i)
    if (grid->cells()[i] == maps::CellState::Free) free.push_back(i);
  if (free.size() < 2) throw maps::InvalidArgument("the map has fewer than two free cells");
  maps::GridSearch search;
  std::vector<plugin::GridQuery> out;
  for (int attempt = 0; out.size() < count && attempt < 200 * static_cast<int>(count); ++attempt) {
    const maps::Cell s = grid->cellOf(free[maps::uniformBelow(rng, free.size())]);
    const std::vector<double> d = search.distancesFrom(*grid, s);
    std::vector<std::size_t> far;
    for (std::size_t i : free)
      if (std::isfinite(d[i]) && d[i] >= minDistance) far.push_back(i);
    if (far.empty()) continue;
    const maps::Cell g = grid->cellOf(far[maps::uniformBelow(rng, far.size())]);
    out.push_back({grid, s, g, "pair " + std::to_string(out.size())});
  }
  if (out.size() < count)
    throw maps::InvalidArgument("found only " + std::to_string(out.size()) + " start/goal pairs at least " +
                                std::to_string(minDistance) + " cells apart; lower --min-distance");
  return out;
}

// The families of --family A,B,...: each named once, each a MapFamilies.h name.
std::vector<maps::MapFamily> parseFamilies(const std::string& text) {
  std::string names;
  for (maps::MapFamily f : maps::allMapFamilies())
    names += (names.empty() ? "" : ", ") + maps::mapFamilyName(f);
  std::vector<maps::MapFamily> out;
  for (const std::string& name : splitCommaList(text)) {
    const auto& all = maps::allMapFamilies();
    const auto it = std::find_if(all.begin(), all.end(),
                                 [&](maps::MapFamily f) { return maps::mapFamilyName(f) == name; });
    if (it == all.end())
      throw UsageError("--family: unknown family " + maps::quoteExcerpt(name, 40) + " (families: " + names +
                       ")");
    if (std::find(out.begin(), out.end(), *it) != out.end())
      throw UsageError("--family: " + name + " is given twice");
    out.push_back(*it);
  }
  if (out.empty()) throw UsageError("--family needs at least one of " + names);
  return out;
}

// K maps of each family, one query each drawn over the map's free space (any direction, at least minDistance
// apart). Each family draws from its own engine, seeded by the seed and the family, so that a family's maps
// do not depend on which other families are listed.
std::vector<plugin::GridQuery> familyQueries(const std::vector<maps::MapFamily>& families,
                                             const maps::MapFamilyOptions& options, std::size_t k,
                                             double minDistance, std::uint64_t seed) {
  std::vector<plugin::GridQuery> out;
  for (maps::MapFamily f : families) {
    maps::Rng rng(seed + 0x9E3779B97F4A7C15ULL * (static_cast<std::uint64_t>(f) + 1));
    const std::string name = maps::mapFamilyName(f);
    for (std::size_t i = 0; i < k; ++i) {
      auto grid = std::make_shared<const maps::OccupancyGrid>(maps::generateMapFamily(f, options, rng));
      const maps::Query q = maps::drawQuery(*grid, rng, minDistance);
      out.push_back({grid, q.start, q.goal, name + " " + std::to_string(i), name});
    }
  }
  return out;
}

// The keys of an experiment file's [problem] and [benchmark] sections and the options they set.
const std::map<std::string, std::string>& experimentKeys() {
  static const std::map<std::string, std::string> keys{{"problem.map", "map"},
                                                       {"problem.scen", "scen"},
                                                       {"problem.start", "start"},
                                                       {"problem.goal", "goal"},
                                                       {"problem.start_m", "start-m"},
                                                       {"problem.goal_m", "goal-m"},
                                                       {"problem.zmin", "zmin"},
                                                       {"problem.zmax", "zmax"},
                                                       {"problem.inflate", "inflate"},
                                                       {"problem.unknown_free", "unknown-free"},
                                                       {"problem.random", "random"},
                                                       {"problem.family", "family"},
                                                       {"problem.density", "density"},
                                                       {"problem.maps", "maps"},
                                                       {"problem.size", "size"},
                                                       {"problem.seed", "seed"},
                                                       {"problem.pairs", "pairs"},
                                                       {"problem.min_distance", "min-distance"},
                                                       {"problem.name", "title"},
                                                       {"problem.scenarios", "scenarios"},
                                                       {"problem.allow_unsolvable", "allow-unsolvable"},
                                                       {"benchmark.time_limit", "time"},
                                                       {"benchmark.mem_limit", "memory"},
                                                       {"benchmark.run_count", "runs"},
                                                       {"benchmark.output", "output"},
                                                       {"benchmark.motion_check", "motion-check"},
                                                       {"benchmark.first_solution", "first-solution"},
                                                       {"benchmark.query", "query"}};
  return keys;
}

// An experiment file in the INI form of OMPL.app's ompl_benchmark, read with Boost.Program_options' config
// file parser as OMPL.app reads it: [problem], [benchmark] and [planner] sections, '#' comments. The first
// two set the equivalent options (settings, stored after the command line so that it overrides them); each
// [planner] line NAME=key:value,key:value adds a planner named NAME, of the type its name gives (rrtconnect,
// gridastar, ..., case-insensitive, or TYPE_SUFFIX for a second instance of one type) or a DQNPlanner when
// NAME starts with "dqn" (its model: model:FILE;
// without it, the shipped default model).
struct Experiment {
  std::vector<po::option> settings;
  std::vector<std::string> planners;
  std::map<std::string, std::string> types;
  std::map<std::string, std::string> models;  // "": the default model
  std::set<std::string> shipped;              // the planners whose model is a shipped model's name
  std::map<std::string, std::map<std::string, std::string>> parameters;
};

void addExperimentPlanner(const std::string& file, const std::string& name, const std::string& value,
                          Experiment& x) {
  std::map<std::string, std::string> params;
  for (const std::string& kv : splitCommaList(value)) {
    const auto colon = kv.find(':');
    if (colon == std::string::npos || colon == 0)
      throw maps::FormatError(file, "planner '" + name + "': parameters are key:value, got '" + kv + "'");
    params[kv.substr(0, colon)] = kv.substr(colon + 1);
  }
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  const std::string lower = lowerCase(name);
  if (lower.rfind("dqn", 0) == 0) {
    // model:FILE relative to the experiment file, or a shipped model's name (model:fast; a file of that name
    // beside the experiment file wins), resolved once the command line's --model had its say.
    const std::string given = params.count("model") ? params["model"] : "";
    const std::filesystem::path model(given);
    std::error_code ec;
    const bool shipped = isShippedModelName(given) && !std::filesystem::is_regular_file(base / model, ec);
    if (shipped) x.shipped.insert(name);
    x.models[name] = shipped || model.empty() || model.is_absolute() ? given : (base / model).string();
    params.erase("model");
  } else {
    // TYPE or TYPE_SUFFIX: a second instance of a type under its own name (gridwindow_penalty = ...).
    std::optional<std::string> type = plugin::canonicalPlannerName(name);
    for (std::size_t u = name.find('_'); !type && u != std::string::npos; u = name.find('_', u + 1))
      type = plugin::canonicalPlannerName(name.substr(0, u));
    if (!type)
      throw maps::FormatError(file, "unknown planner '" + name + "' in [planner] (known: " +
                                        plugin::knownPlannerList() + ", or dqn with a model)");
    x.types[name] = *type;
  }
  if (std::find(x.planners.begin(), x.planners.end(), name) != x.planners.end())
    throw maps::FormatError(file, "planner '" + name + "' is listed twice in [planner]");
  x.planners.push_back(name);
  if (!params.empty()) x.parameters[name] = params;
}

Experiment readExperiment(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw maps::FileError(file, std::strerror(errno));
  std::vector<po::option> options;
  try {
    options = po::parse_config_file(in, po::options_description(), true).options;
  } catch (const po::error& e) {
    throw maps::FormatError(file, e.what());
  }
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  Experiment x;
  for (po::option& o : options) {
    const std::string key = o.string_key;
    const std::string value = o.value.empty() ? std::string() : o.value.front();
    if (key.rfind("planner.", 0) == 0) {
      addExperimentPlanner(file, key.substr(8), value, x);
      continue;
    }
    const auto it = experimentKeys().find(key);
    if (it == experimentKeys().end()) {
      const auto dot = key.find('.');
      throw maps::FormatError(file, dot == std::string::npos ? "'" + key + "' is outside a section"
                                                             : "[" + key.substr(0, dot) + "] has no key '" +
                                                                   key.substr(dot + 1) + "'");
    }
    o.string_key = it->second;
    o.unregistered = false;
    if (it->second == "unknown-free" || it->second == "allow-unsolvable" ||
        it->second == "first-solution") {  // switches: "1" or "true" sets them
      if (value != "1" && value != "true") continue;
      o.value.clear();
    } else if (it->second == "map" || it->second == "scen" || it->second == "output") {
      const std::filesystem::path p(value);
      if (p.is_relative() && !base.empty()) o.value = {(base / p).string()};
    }
    x.settings.push_back(o);
  }
  if (x.planners.empty()) throw maps::FormatError(file, "no planners: list them in a [planner] section");
  return x;
}

// The outputs PREFIX.log, .db, .md, _summary.png and _paths.png can be created: checked before the work
// starts.
void checkOutputPrefix(const std::string& prefix) {
  const std::filesystem::path p(prefix);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw UsageError("--output must be a path prefix that ends in a file name (e.g. runs/bench), got '" +
                     prefix + "'");
  const std::filesystem::path dir = p.parent_path();
  std::error_code ec;
  if (!dir.empty() && !std::filesystem::is_directory(dir, ec)) {
    std::filesystem::create_directories(dir, ec);
    if (ec) throw maps::FileError(dir.string(), "cannot create the output directory: " + ec.message());
  }
  for (const char* suffix : {".log", ".db", ".md", "_queries.csv", "_summary.png", "_paths.png"})
    checkOutputFile("--output", prefix + suffix);
}

// PREFIX_queries.csv: every query of the run (numbered in the whole map set, as the log's `query`), its
// endpoints in the map file's cell numbering and in metres, and its grid-optimal length, so that a query
// drawn at random can be rerun with plan or read off a figure.
void writeQueries(const std::string& file, const std::vector<plugin::GridQuery>& queries,
                  const maps::CellFrame& frame, const std::vector<plugin::RunRecord>& runs) {
  std::vector<double> optimal(queries.size(), std::numeric_limits<double>::quiet_NaN());
  for (const plugin::RunRecord& r : runs)
    if (r.query < optimal.size()) optimal[r.query] = r.optimal;
  const auto field = [](const std::string& text) {  // RFC 4180: a field with a comma or quote is quoted
    if (text.find_first_of(",\"\n") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
  };
  maps::writeFileAtomically(file, [&](std::ostream& out) {
    out.precision(10);
    out << "query,label,group,start_x,start_y,goal_x,goal_y,start_x_m,start_y_m,goal_x_m,goal_y_m,"
           "optimal_m,optimal_cells\n";
    for (std::size_t k = 0; k < queries.size(); ++k) {
      const plugin::GridQuery& q = queries[k];
      const maps::Cell s = frame.toFile(q.start), g = frame.toFile(q.goal);
      const maps::WorldPoint sm = q.grid->cellCenter(q.start), gm = q.grid->cellCenter(q.goal);
      out << q.id.value_or(k) << ',' << field(q.label) << ',' << field(q.group) << ',' << s.x << ',' << s.y
          << ',' << g.x << ',' << g.y << ',' << maps::metreText(*q.grid, sm.x) << ','
          << maps::metreText(*q.grid, sm.y) << ',' << maps::metreText(*q.grid, gm.x) << ','
          << maps::metreText(*q.grid, gm.y) << ',';
      if (std::isfinite(optimal[k]))
        out << optimal[k] << ',' << optimal[k] / q.grid->resolution();
      else
        out << "inf,inf";
      out << '\n';
    }
  });
}

// A .scen's optimal lengths agree with the map's to this relative tolerance (MovingAI writes 8 digits).
constexpr double kScenTolerance = 1e-3;

// One stderr line when some of the \p total scenarios of \p scen state an optimal length other than \p map's
// (the scenario and the grid's optimum in cells, infinity when unsolvable): a sign that the .scen belongs to
// another map. The benchmark runs on.
void warnScenarioLengths(const std::string& scen, const std::string& map,
                         const std::vector<std::pair<const maps::Scenario*, double>>& disagreeing,
                         std::size_t total) {
  if (disagreeing.empty()) return;
  const auto& [first, optimum] = disagreeing.front();
  std::ostringstream grid;
  if (std::isfinite(optimum))
    grid << std::setprecision(10) << optimum << " cells";
  else
    grid << "no path";
  std::cerr << "benchmark: warning: " << disagreeing.size() << " of " << total << " scenarios of " << scen
            << " state an optimal length more than " << shortestDecimal(100 * kScenTolerance) << " % from "
            << map << "'s (first: line " << first->line << " states " << shortestDecimal(first->optimalLength)
            << " cells, the map gives " << grid.str() << "): is the .scen for this map?\n";
}

constexpr long long kMaxQueryIndex = 100000000;  // --query: fewer queries than kMaxRuns

// The query PREFIX_paths.png draws, as an index into the queries this run holds: --query K numbers the map
// set's queries before --shard i/n keeps those with k % n == i (default: the first query this run holds).
// Throws std::runtime_error (exit 1) naming --query when the map set or the shard has no query K.
std::size_t pictureQuery(const po::variables_map& vm, std::size_t total) {
  if (!vm.count("query")) return 0;
  const auto k = static_cast<std::size_t>(vm["query"].as<long long>());
  if (k >= total)
    throw std::runtime_error(
        "--query " + std::to_string(k) + ": the map set has " + std::to_string(total) + " quer" +
        (total == 1 ? "y, number 0" : "ies, numbered 0 to " + std::to_string(total - 1)));
  if (!vm.count("shard")) return k;
  const auto [i, n] = parseShard(vm["shard"].as<std::string>());
  if (k % n != i)
    throw std::runtime_error("--query " + std::to_string(k) + ": not in --shard " +
                             vm["shard"].as<std::string>() + ", which holds the queries k with k % " +
                             std::to_string(n) + " = " + std::to_string(i));
  return k / n;
}

}  // namespace

int benchmarkCommand(const std::vector<std::string>& args) {
  std::string plannerList;
  for (const auto& p : plugin::defaultBenchmarkPlanners())
    plannerList += (plannerList.empty() ? "" : ",") + p;
  po::options_description maps("Map set (one of --map, --random or --family)");
  maps.add_options()("map", po::value<std::string>(), "a map file (.bt .ot .yaml .map .txt .pgm .ppm .png)")(
      "scen", po::value<std::string>(), "MovingAI .scen: take start and goal from its lines");
  addRanged<long long>(maps, "scenarios", 0, 1000000, 0, "use at most this many .scen lines (0: all)");
  addRanged<long long>(maps, "pairs", 1, kMaxPairs, 20,
                       "otherwise: this many random connected start/goal pairs on free cells");
  addRanged<double>(maps, "min-distance", 0.0, 1e6, std::nullopt,
                    "random pairs are at least this many cells apart (default: side / 4)");
  addRanged<long long>(maps, "random", 0, kMaxWorldSide * kMaxWorldSide, std::nullopt,
                       "random worlds with this many obstacle cells (paper: 75 complex, 40 simple)");
  maps.add_options()(
      "family", po::value<std::string>(),
      "generated map families A,B,... (random, rooms, mazes, corridors, offices): --maps maps of "
      "each, SIZE x SIZE cells, one query each over free space, at least --min-distance apart");
  addRanged<double>(maps, "density", 0.05, 0.35, 0.2, "--family random: fraction of obstacle cells");
  addRanged<long long>(maps, "maps", 1, kMaxWorlds, 20, "number of random worlds (of each family)");
  addRanged<long long>(maps, "size", 2, kMaxWorldSide, 20,
                       "random worlds are SIZE x SIZE cells (families: 16 to 1024)");
  maps.add_options()("allow-unsolvable", po::bool_switch(),
                     "keep random worlds whose start cannot reach the goal");
  addRanged<long long>(
      maps, "seed", 0, std::numeric_limits<long long>::max(), 1,
      "seed of the random worlds and pairs, and of OMPL's sampling planners (ompl::RNG::setSeed "
      "before any planner is made; seeds outside [1, 2147483562] are mixed into that range), "
      "so the same command repeats the runs of the planners that stop at a solution");
  maps.add(queryOptions());
  maps.add(projectionOptions());
  po::options_description run("Benchmark");
  run.add_options()(
      "config", po::value<std::string>(),
      "experiment file in OMPL.app's INI form ([problem], [benchmark], [planner]; '#' comments); the "
      "command line overrides its settings")(
      "planners", po::value<std::string>()->default_value(plannerList),
      "comma-separated planners; DQN (default safeguards) and DQN_plain (none) are the shipped "
      "default model ($OMPL_DQN_MODEL, else models/default.model) unless "
      "--model DQN=FILE names another")(
      "model", po::value<std::vector<std::string>>(),
      "NAME=FILE: a trained model (a file from ompl_dqn train, or a shipped model: default, fast) as planner "
      "NAME (default safeguards) and NAME_plain (none); repeatable; with --config, replaces the model of the "
      "experiment's planner NAME (whose [planner] line may name one with model:FILE or model:fast)");
  addRanged<long long>(run, "runs", 1, kMaxRunsPerQuery, 1, "runs of each planner on each query");
  addRanged<double>(run, "time", 0.001, 86400.0, 1.0, "time limit of a run, seconds");
  addRanged<double>(run, "memory", 1.0, 1048576.0, 4096.0, "memory limit of a run, MB");
  addRanged<long long>(run, "query", 0, kMaxQueryIndex, std::nullopt,
                       "the query PREFIX_paths.png draws, numbered from 0 over the map set before --shard "
                       "(default: the first query of the run)");
  run.add_options()("output", po::value<std::string>()->required(),
                    "writes PREFIX.log, PREFIX.db, PREFIX.md and PREFIX_*.png. The log and the database hold "
                    "one OMPL experiment (Planner Arena's problem) named after the map set: the title with "
                    "every run of spaces and punctuation as one _; each run is one planner on one query, and "
                    "records the query's number in the map set (run property query)")(
      "title", po::value<std::string>(), "title of the summary and figures, and the experiment's name")(
      "shard", po::value<std::string>(),
      "run only queries k with k % n == i, given as i/n; every shard's experiment has the map set's "
      "name and its runs keep the queries' numbers, so one call merges the shards' logs: "
      "ompl_benchmark_statistics a.log b.log -d all.db")(
      "first-solution", po::bool_switch(),
      "optimizing planners (RRT*, PRM, PRM*, BIT*, ...) stop at their first solution: the problem's "
      "objective is path length with an infinite cost threshold (without it they use the whole --time on "
      "every query)")(
      "motion-check", po::value<std::string>()->default_value("exact"),
      "exact: segments checked cell by cell on the grid; sampled: OMPL's default DiscreteMotionValidator "
      "(for comparison: it slips through pinches)");
  maps.add(run);
  po::variables_map vm;
  std::optional<Experiment> experiment;
  const auto readConfig = [&](po::variables_map& given) {
    if (!given.count("config")) return;
    experiment = readExperiment(given["config"].as<std::string>());
    po::parsed_options fromFile(&maps);
    fromFile.options = experiment->settings;
    po::store(fromFile, given);
  };
  if (!parse(
          "benchmark",
          "(--map FILE [--scen FILE] | --random N --maps K [--size W --seed S] | --family A,B,... --maps K "
          "[--size W --density D --seed S]) --planners A,B,... "
          "[--model NAME=FILE]... --runs R --time T [--first-solution] --output PREFIX [--shard i/n]",
          maps, {}, args, vm, readConfig))
    return 0;

  const std::string prefix = vm["output"].as<std::string>();
  checkOutputPrefix(prefix);
  plugin::requireBenchmarkStatistics(prefix + ".db");

  const bool haveMap = vm.count("map") > 0, haveRandom = vm.count("random") > 0,
             haveFamily = vm.count("family") > 0;
  if (haveMap + haveRandom + haveFamily != 1)
    throw UsageError("give exactly one of --map FILE, --random N or --family A,B,...");
  if (vm.count("scen") && !haveMap) throw UsageError("--scen needs --map");
  const QueryOption query = queryFrom(vm);
  if (!haveMap && (query.cells || query.metres))
    throw UsageError(
        "--start/--goal and --start-m/--goal-m need --map (random worlds and families draw their "
        "own queries)");
  const std::uint64_t seed = static_cast<std::uint64_t>(vm["seed"].as<long long>());
  maps::Rng rng(seed);
  std::vector<plugin::GridQuery> queries;
  maps::CellFrame frame;  // how the map file numbers its cells: the queries file writes them so
  std::string title;
  if (haveFamily) {
    const std::vector<maps::MapFamily> families = parseFamilies(vm["family"].as<std::string>());
    maps::MapFamilyOptions o;
    o.width = o.height = static_cast<int>(vm["size"].as<long long>());
    o.density = vm["density"].as<double>();
    try {
      o.validate();
    } catch (const maps::InvalidArgument& e) {
      throw UsageError(std::string("--family/--size/--density: ") + e.what());
    }
    const std::size_t k = static_cast<std::size_t>(vm["maps"].as<long long>());
    if (static_cast<double>(k) * families.size() * o.width * o.height > kMaxWorldCells)
      throw UsageError("--maps x families x --size x --size must be at most " +
                       std::to_string(kMaxWorldCells) + " cells");
    const double minDistance = vm.count("min-distance") ? vm["min-distance"].as<double>() : o.width / 4.0;
    try {
      queries = familyQueries(families, o, k, minDistance, seed);
    } catch (const maps::InvalidArgument& e) {
      throw UsageError(std::string("--min-distance: ") + e.what());
    }
    std::string names;
    for (maps::MapFamily f : families) names += (names.empty() ? "" : ", ") + maps::mapFamilyName(f);
    title = std::to_string(k) + " maps of each family (" + names + "), " + std::to_string(o.width) + "x" +
            std::to_string(o.height) + ", seed " + std::to_string(seed);
  } else if (haveRandom) {
    maps::RandomWorldOptions o;
    o.width = o.height = static_cast<int>(vm["size"].as<long long>());
    if (vm["random"].as<long long>() > static_cast<long long>(o.width) * o.height - 2)
      throw UsageError("--random must be in [0, SIZE x SIZE - 2] = [0, " +
                       std::to_string(static_cast<long long>(o.width) * o.height - 2) + "]");
    o.obstacles = static_cast<int>(vm["random"].as<long long>());
    o.solvableOnly = !vm["allow-unsolvable"].as<bool>();
    try {
      o.validate();
    } catch (const maps::InvalidArgument& e) {
      throw UsageError(std::string("--random/--size: ") + e.what());
    }
    const std::size_t k = static_cast<std::size_t>(vm["maps"].as<long long>());
    if (static_cast<double>(k) * o.width * o.height > kMaxWorldCells)
      throw UsageError("--maps x --size x --size must be at most " + std::to_string(kMaxWorldCells) +
                       " cells, got " + std::to_string(k) + " x " + std::to_string(o.width) + " x " +
                       std::to_string(o.width));
    for (std::size_t i = 0; i < k; ++i) {
      maps::RandomWorld w = maps::generateRandomWorld(o, rng);
      queries.push_back({std::make_shared<maps::OccupancyGrid>(std::move(w.grid)), w.start, w.goal,
                         "world " + std::to_string(i)});
    }
    title = std::to_string(k) + " random " + std::to_string(o.width) + "x" + std::to_string(o.height) +
            " worlds, " + std::to_string(o.obstacles) + " obstacles, seed " + std::to_string(seed);
  } else {
    const std::string file = vm["map"].as<std::string>();
    maps::LoadedMap m = maps::loadMap(file, projectionFrom(vm));
    reportProjection(file, m);
    auto grid = std::make_shared<const maps::OccupancyGrid>(std::move(m.grid));
    const std::string name = std::filesystem::path(file).filename().string();
    frame = m.cells;
    if (const auto endpoints = query.on(*grid, frame)) {
      checkEndpoints(*grid, frame, endpoints->first, endpoints->second, file);
      queries.push_back({grid, endpoints->first, endpoints->second, name});
    } else if (vm.count("scen")) {
      const auto scen = maps::readMovingAIScenarios(vm["scen"].as<std::string>());
      const std::size_t limit = static_cast<std::size_t>(vm["scenarios"].as<long long>());
      std::vector<std::pair<const maps::Scenario*, double>> disagreeing;  // with the grid's optimum
      maps::GridSearch search;
      for (std::size_t i = 0; i < scen.size() && (limit == 0 || i < limit); ++i) {
        if (scen[i].mapWidth != grid->width() || scen[i].mapHeight != grid->height())
          throw maps::FormatError(vm["scen"].as<std::string>(), scen[i].line, true,
                                  "scenario map size differs from the map's");
        checkEndpoints(*grid, frame, scen[i].start, scen[i].goal,
                       vm["scen"].as<std::string>() + " line " + std::to_string(scen[i].line));
        queries.push_back({grid, scen[i].start, scen[i].goal, "scen " + std::to_string(i)});
        const maps::SearchResult best = search.astar(*grid, scen[i].start, scen[i].goal);
        const double optimum = best.solved() ? best.length : std::numeric_limits<double>::infinity();
        // A scenario between unconnected cells disagrees whatever length it states.
        if (!std::isfinite(optimum) ||
            !(std::abs(optimum - scen[i].optimalLength) <= kScenTolerance * optimum))
          disagreeing.emplace_back(&scen[i], optimum);
      }
      warnScenarioLengths(vm["scen"].as<std::string>(), file, disagreeing, queries.size());
    } else if (m.start && m.goal) {
      checkEndpoints(*grid, frame, *m.start, *m.goal, file);
      queries.push_back({grid, *m.start, *m.goal, name});
    } else {
      const double minDistance = vm.count("min-distance") ? vm["min-distance"].as<double>()
                                                          : std::max(grid->width(), grid->height()) / 4.0;
      queries = randomPairs(grid, static_cast<std::size_t>(vm["pairs"].as<long long>()), minDistance, rng);
      title = name + ": " + std::to_string(queries.size()) + " random pairs, seed " + std::to_string(seed);
    }
    if (title.empty())
      title =
          name + ": " + std::to_string(queries.size()) + (queries.size() == 1 ? " query" : " queries") +
          (vm.count("scen") ? " of " + std::filesystem::path(vm["scen"].as<std::string>()).filename().string()
                            : "");
  }
  if (!haveMap) frame.height = queries.front().grid->height();
  if (vm.count("title")) title = vm["title"].as<std::string>();
  const std::size_t drawnQuery = pictureQuery(vm, queries.size());
  // One experiment per map set, named after it in every shard; a run records its query's number in the set.
  const std::string experimentName = plugin::experimentNameFor(title);
  const std::size_t mapSetQueries = queries.size();
  for (std::size_t k = 0; k < queries.size(); ++k) queries[k].id = k;
  std::pair<std::size_t, std::size_t> shard{0, 1};
  if (vm.count("shard")) {
    shard = parseShard(vm["shard"].as<std::string>());
    std::vector<plugin::GridQuery> mine;
    for (std::size_t k = 0; k < queries.size(); ++k)
      if (k % shard.second == shard.first) mine.push_back(queries[k]);
    if (mine.empty()) throw UsageError("--shard " + vm["shard"].as<std::string>() + " holds no query");
    queries = std::move(mine);
    title += " (shard " + vm["shard"].as<std::string>() + ")";
  }

  plugin::GridBenchmarkConfig config;
  config.experimentName = experimentName;
  config.experimentProperties = {{"map_set_queries INTEGER", std::to_string(mapSetQueries)},
                                 {"shard INTEGER", std::to_string(shard.first)},
                                 {"shards INTEGER", std::to_string(shard.second)}};
  config.samplingSeed = plugin::samplingSeedFor(seed);
  config.firstSolution = vm["first-solution"].as<bool>();
  config.queries = queries;
  config.planners = splitCommaList(vm["planners"].as<std::string>());
  if (experiment) {
    config.planners = experiment->planners;
    config.types = experiment->types;
    config.models = experiment->models;
    config.parameters = experiment->parameters;
  }
  std::set<std::string> overridden;  // experiment-file planners whose model --model replaced
  if (vm.count("model"))
    for (const std::string& m : vm["model"].as<std::vector<std::string>>()) {
      const auto eq = m.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == m.size())
        throw UsageError("--model expects NAME=FILE, got '" + m + "'");
      const std::string name = m.substr(0, eq);
      if (experiment &&
          experiment->models.count(name)) {  // overrides the experiment file's model of that name
        config.models[name] = modelArgument(m.substr(eq + 1));
        overridden.insert(name);
        continue;
      }
      if (!config.models.emplace(name, modelArgument(m.substr(eq + 1))).second)
        throw UsageError("--model " + name + " given twice");
      config.planners.push_back(name);
      config.planners.push_back(name + "_plain");
    }
  // The default model's names are matched case-insensitively like every planner's ("dqn", "Dqn_Plain"),
  // unless a model of that very name was given.
  for (std::string& p : config.planners) {
    if (config.models.count(p)) continue;
    if (lowerCase(p) == lowerCase(kDefaultDqn)) p = kDefaultDqn;
    if (lowerCase(p) == lowerCase(kDefaultDqn) + "_plain") p = std::string(kDefaultDqn) + "_plain";
  }
  // DQN and DQN_plain without a model of their own, and experiment-file dqn planners without model:FILE: the
  // shipped default model.
  const bool defaultDqn = std::any_of(
      config.planners.begin(), config.planners.end(),
      [](const std::string& p) { return p == kDefaultDqn || p == std::string(kDefaultDqn) + "_plain"; });
  if (defaultDqn && !config.models.count(kDefaultDqn)) config.models[kDefaultDqn] = "";
  if (experiment)
    for (const std::string& name : experiment->shipped)
      if (!overridden.count(name)) config.models[name] = shippedModelFile(config.models[name]);
  for (auto& [name, file] : config.models)
    if (file.empty()) {
      file = defaultModelFile();
      std::cerr << "benchmark: " << name << " is the default model " << file << "\n";
    }
  config.runsPerQuery = static_cast<unsigned>(vm["runs"].as<long long>());
  config.timeLimit = vm["time"].as<double>();
  config.memoryLimit = vm["memory"].as<double>();
  const std::string motion = vm["motion-check"].as<std::string>();
  if (motion != "exact" && motion != "sampled") throw UsageError("--motion-check must be exact or sampled");
  config.exactMotions = motion == "exact";
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  if (static_cast<double>(config.planners.size()) * queries.size() * config.runsPerQuery > kMaxRuns)
    throw UsageError("planners x queries x --runs must be at most " + std::to_string(kMaxRuns) + " runs");
  config.logFile = prefix + ".log";  // written atomically by runGridBenchmark
  installStopHandlers();             // SIGINT/SIGTERM end the benchmark between two runs
  config.stop = [] { return stopRequested().load(); };
  std::cerr << "benchmark: " << title << "; " << config.planners.size() << " planners x " << queries.size()
            << " queries x " << config.runsPerQuery << " runs, " << config.timeLimit << " s limit"
            << (config.firstSolution ? " (optimizing planners stop at their first solution)" : "")
            << "; experiment " << experimentName << ", sampling seed " << *config.samplingSeed << "\n";
  // Progress every kProgressEvery seconds, and once at the end.
  auto lastShown = std::chrono::steady_clock::now();
  config.onRun = [&](const plugin::BenchmarkProgress& p) {
    const auto now = std::chrono::steady_clock::now();
    if (p.runsDone < p.runsTotal && std::chrono::duration<double>(now - lastShown).count() < kProgressEvery)
      return;
    lastShown = now;
    std::cerr << plugin::progressLine(p) << std::endl;
  };

  // The first run of every planner on the --query is drawn.
  std::vector<maps::PathOverlay> paths;
  std::vector<std::string> drawn;
  const auto onPath = [&](const std::string& planner, std::size_t q,
                          const std::vector<maps::WorldPoint>& pts) {
    if (q != drawnQuery || std::find(drawn.begin(), drawn.end(), planner) != drawn.end()) return;
    drawn.push_back(planner);
    const auto it = std::find(config.planners.begin(), config.planners.end(), planner);
    const std::size_t i = static_cast<std::size_t>(it - config.planners.begin());
    paths.push_back({pts, seriesColour(i), planner + (pts.empty() ? " (failed)" : "")});
  };
  plugin::GridBenchmarkResult result;
  try {
    result = plugin::runGridBenchmark(config, onPath);
  } catch (const plugin::BenchmarkStopped&) {
    std::cerr << "benchmark: stopped; no outputs written\n";
    return 130;
  }
  plugin::writeBenchmarkDatabase(prefix + ".log", prefix + ".db");

  // Per family (when the queries have one) and per octant of the goal direction.
  std::string tables;
  if (const auto groups = plugin::summarizeGroups(result.runs, queries, config.planners); !groups.empty()) {
    std::string reference =
        "GridAStar";  // the expansions beside which the others' are shown, by its name here
    for (const std::string& p : config.planners)
      if (const auto t = config.types.find(p); t != config.types.end() && t->second == "GridAStar")
        reference = p;
    tables += "\n" + plugin::groupMarkdown("Per family", groups, reference);
  }
  tables += "\n" + plugin::directionMarkdown("Direction balance: success per octant of the goal direction",
                                             plugin::directionBalance(result.runs, queries, config.planners));
  const std::string stem = std::filesystem::path(prefix).filename().string();
  std::ostringstream md;
  md << plugin::summaryMarkdown(title, result.summaries) << tables << "\nMade by: `"
     << commandLine("benchmark", args) << "`\n\nDatabase: `" << stem << ".db`, experiment `" << experimentName
     << "` (Planner Arena's problem; the shards of a map set share it), a run per planner, query and "
        "repetition; the run property `query` is the query's number in the map set"
     << (config.firstSolution ? "; optimizing planners stopped at their first solution" : "")
     << "; sampling seed " << *config.samplingSeed << ".\n\n![summary](" << stem
     << "_summary.png)\n![paths on " << queries[drawnQuery].label << "](" << stem << "_paths.png)\n";
  maps::writeFileAtomically(prefix + ".md", [&](std::ostream& out) { out << md.str(); });
  writeQueries(prefix + "_queries.csv", queries, frame, result.runs);
  writeBenchmarkFigure(prefix + "_summary.png", title, result.runs, config.planners);
  maps::RenderOptions r;
  r.paths = paths;
  const plugin::GridQuery& q = queries[drawnQuery];
  r.start = q.start;
  r.cells = frame.convention;
  r.goal = q.goal;
  r.title = title + " - " + q.label + ", first run of each planner";
  maps::renderPng(*q.grid, prefix + "_paths.png", r);

  std::cout << plugin::summaryMarkdown(title, result.summaries) << tables << "\nwrote " << prefix << ".log, "
            << prefix << ".db, " << prefix << ".md, " << prefix << "_queries.csv (cells: " << frame.describe()
            << "; metres), " << prefix << "_summary.png, " << prefix << "_paths.png\n";
  return 0;
}

}  // namespace ompl_dqn::cli
