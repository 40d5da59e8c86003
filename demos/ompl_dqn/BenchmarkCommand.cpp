// ompl_dqn benchmark: one OMPL Benchmark experiment over a map set, its log, database, summary and figures.

#include <unistd.h>

#include <algorithm>
#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "Cli.h"
#include "Figures.h"
#include "ompl_dqn/maps/AtomicFile.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/MovingAI.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/plugin/GridBenchmark.h"
#include "ompl_dqn/plugin/PlannerFactory.h"

namespace ompl_dqn::cli {

namespace {

std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(item);
  return out;
}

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

// An experiment file in the INI form of OMPL.app's ompl_benchmark: [problem], [benchmark] and [planner]
// sections. The first two become the equivalent options; each [planner] line NAME=key:value,key:value adds a
// planner named NAME, of the type its name gives (rrtconnect, gridastar, ..., case-insensitive) or a
// DQNPlanner when NAME starts with "dqn" (its model: model:FILE).
struct Experiment {
  std::vector<std::string> args;
  std::vector<std::string> planners;
  std::map<std::string, std::string> types, models;
  std::map<std::string, std::map<std::string, std::string>> parameters;
};

Experiment readExperiment(const std::string& file) {
  namespace pt = boost::property_tree;
  pt::ptree tree;
  try {
    pt::ini_parser::read_ini(file, tree);
  } catch (const pt::ini_parser_error& e) {
    throw maps::FormatError(file, e.line(), true, e.message());
  }
  Experiment x;
  const pt::ptree none;  // get_child's fallback must outlive the loops below
  const std::map<std::string, std::string> problem{{"map", "--map"},
                                                   {"scen", "--scen"},
                                                   {"start", "--start"},
                                                   {"goal", "--goal"},
                                                   {"zmin", "--zmin"},
                                                   {"zmax", "--zmax"},
                                                   {"inflate", "--inflate"},
                                                   {"random", "--random"},
                                                   {"maps", "--maps"},
                                                   {"size", "--size"},
                                                   {"seed", "--seed"},
                                                   {"pairs", "--pairs"},
                                                   {"min_distance", "--min-distance"},
                                                   {"name", "--title"},
                                                   {"scenarios", "--scenarios"}};
  const std::map<std::string, std::string> bench{{"time_limit", "--time"},
                                                 {"mem_limit", "--memory"},
                                                 {"run_count", "--runs"},
                                                 {"output", "--output"},
                                                 {"motion_check", "--motion-check"}};
  const std::filesystem::path base = std::filesystem::path(file).parent_path();
  const auto relative = [&](const std::string& v) {
    const std::filesystem::path p(v);
    return p.is_relative() && !base.empty() ? (base / p).string() : v;
  };
  for (const auto& [section, table] :
       std::vector<std::pair<std::string, const std::map<std::string, std::string>*>>{{"problem", &problem},
                                                                                      {"benchmark", &bench}})
    for (const auto& [key, node] : tree.get_child(section, none)) {
      const std::string value = node.get_value<std::string>();
      if (key == "unknown_free" || key == "allow_unsolvable") {
        if (value == "1" || value == "true")
          x.args.push_back(key == "unknown_free" ? "--unknown-free" : "--allow-unsolvable");
        continue;
      }
      const auto it = table->find(key);
      if (it == table->end()) throw maps::FormatError(file, "[" + section + "] has no key '" + key + "'");
      x.args.push_back(it->second);
      x.args.push_back(key == "map" || key == "scen" || key == "output" ? relative(value) : value);
    }
  const auto names = plugin::plannerNames();
  for (const auto& [name, node] : tree.get_child("planner", none)) {
    std::map<std::string, std::string> params;
    for (const std::string& kv : splitList(node.get_value<std::string>())) {
      const auto colon = kv.find(':');
      if (colon == std::string::npos || colon == 0)
        throw maps::FormatError(file, "planner '" + name + "': parameters are key:value, got '" + kv + "'");
      params[kv.substr(0, colon)] = kv.substr(colon + 1);
    }
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (lower.rfind("dqn", 0) == 0) {
      if (!params.count("model")) throw maps::FormatError(file, "planner '" + name + "' needs model:FILE");
      x.models[name] = relative(params["model"]);
      params.erase("model");
    } else {
      std::string type;
      for (const auto& n : names) {
        std::string l = n;
        std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
        if (l == lower) type = n;
      }
      if (type.empty()) throw maps::FormatError(file, "unknown planner '" + name + "' in [planner]");
      x.types[name] = type;
    }
    x.planners.push_back(name);
    if (!params.empty()) x.parameters[name] = params;
  }
  if (x.planners.empty()) throw maps::FormatError(file, "no planners: list them in a [planner] section");
  return x;
}

}  // namespace

int benchmarkCommand(const std::vector<std::string>& givenArgs) {
  // --config FILE: the experiment file's settings, except those the command line gives too.
  std::vector<std::string> args;
  std::optional<Experiment> experiment;
  for (std::size_t i = 0; i < givenArgs.size(); ++i) {
    if (givenArgs[i] == "--config") {
      if (i + 1 == givenArgs.size()) throw UsageError("--config needs a file");
      experiment = readExperiment(givenArgs[++i]);
    } else {
      args.push_back(givenArgs[i]);
    }
  }
  if (experiment) {
    std::vector<std::string> fromFile;
    for (std::size_t i = 0; i < experiment->args.size(); ++i) {
      const std::string& flag = experiment->args[i];
      const bool takesValue = flag != "--unknown-free" && flag != "--allow-unsolvable";
      const bool overridden = std::find(args.begin(), args.end(), flag) != args.end();
      if (!overridden) {
        fromFile.push_back(flag);
        if (takesValue) fromFile.push_back(experiment->args[i + 1]);
      }
      if (takesValue) ++i;
    }
    args.insert(args.begin(), fromFile.begin(), fromFile.end());
  }
  std::string plannerList;
  for (const auto& p : plugin::plannerNames()) plannerList += (plannerList.empty() ? "" : ",") + p;
  po::options_description maps("Map set (either --map or --random)");
  maps.add_options()("map", po::value<std::string>(), "a map file (.bt .ot .yaml .map .txt .pgm .ppm .png)")(
      "scen", po::value<std::string>(), "MovingAI .scen: take start and goal from its lines")(
      "scenarios", po::value<std::size_t>()->default_value(0), "use at most this many .scen lines (0: all)")(
      "start", po::value<std::string>(), "start cell X,Y (with --goal; overrides the file's)")(
      "goal", po::value<std::string>(), "goal cell X,Y")(
      "pairs", po::value<std::size_t>()->default_value(20),
      "otherwise: this many random connected start/goal pairs on free cells")(
      "min-distance", po::value<double>(),
      "random pairs are at least this many cells apart (default: side / 4)")(
      "random", po::value<int>(),
      "random worlds with this many obstacle cells (paper: 75 complex, 40 simple)")(
      "maps", po::value<std::size_t>()->default_value(20), "number of random worlds")(
      "size", po::value<int>()->default_value(20), "random worlds are SIZE x SIZE cells")(
      "allow-unsolvable", po::bool_switch(), "keep random worlds whose start cannot reach the goal")(
      "seed", po::value<std::uint64_t>()->default_value(1), "seed of the random worlds and pairs");
  maps.add(projectionOptions());
  po::options_description run("Benchmark");
  run.add_options()(
      "config", po::value<std::string>(),
      "experiment file in OMPL.app's INI form ([problem], [benchmark], [planner]); options given "
      "after it override it")("planners", po::value<std::string>()->default_value(plannerList),
                              "comma-separated planners")(
      "model", po::value<std::vector<std::string>>(),
      "NAME=FILE: a trained model as planner NAME (default safeguards) and NAME_plain (none); repeatable; "
      "with --config, replaces the model of the experiment's planner NAME")(
      "runs", po::value<unsigned>()->default_value(1), "runs of each planner on each query")(
      "time", po::value<double>()->default_value(1.0), "time limit of a run, seconds")(
      "memory", po::value<double>()->default_value(4096.0), "memory limit of a run, MB")(
      "output", po::value<std::string>()->required(),
      "writes PREFIX.log, PREFIX.db, PREFIX.md and PREFIX_*.png")("title", po::value<std::string>(),
                                                                  "title of the summary and figures")(
      "shard", po::value<std::string>(), "run only queries k with k % n == i, given as i/n")(
      "motion-check", po::value<std::string>()->default_value("exact"),
      "exact: segments checked cell by cell on the grid; sampled: OMPL's default DiscreteMotionValidator "
      "(for comparison: it slips through pinches)");
  maps.add(run);
  po::variables_map vm;
  if (!parse("benchmark",
             "(--map FILE [--scen FILE] | --random N --maps K [--size W --seed S]) --planners A,B,... "
             "[--model NAME=FILE]... --runs R --time T --output PREFIX [--shard i/n]",
             maps, {}, args, vm))
    return 0;

  const bool haveMap = vm.count("map") > 0, haveRandom = vm.count("random") > 0;
  if (haveMap == haveRandom) throw UsageError("give exactly one of --map FILE or --random N");
  if (vm.count("start") != vm.count("goal")) throw UsageError("--start and --goal go together");
  if (vm.count("scen") && !haveMap) throw UsageError("--scen needs --map");
  std::optional<std::pair<maps::Cell, maps::Cell>> endpoints;
  if (vm.count("start"))
    endpoints.emplace(parseCell("start", vm["start"].as<std::string>()),
                      parseCell("goal", vm["goal"].as<std::string>()));
  const std::uint64_t seed = vm["seed"].as<std::uint64_t>();
  maps::Rng rng(seed);
  std::vector<plugin::GridQuery> queries;
  std::string title;
  if (haveRandom) {
    maps::RandomWorldOptions o;
    o.width = o.height = vm["size"].as<int>();
    o.obstacles = vm["random"].as<int>();
    o.solvableOnly = !vm["allow-unsolvable"].as<bool>();
    try {
      o.validate();
    } catch (const maps::InvalidArgument& e) {
      throw UsageError(std::string("--random/--size: ") + e.what());
    }
    const std::size_t k = vm["maps"].as<std::size_t>();
    if (k == 0) throw UsageError("--maps must be at least 1");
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
    auto grid = std::make_shared<const maps::OccupancyGrid>(std::move(m.grid));
    const std::string name = std::filesystem::path(file).filename().string();
    if (endpoints) {
      queries.push_back({grid, endpoints->first, endpoints->second, name});
    } else if (vm.count("scen")) {
      const auto scen = maps::readMovingAIScenarios(vm["scen"].as<std::string>());
      const std::size_t limit = vm["scenarios"].as<std::size_t>();
      for (std::size_t i = 0; i < scen.size() && (limit == 0 || i < limit); ++i) {
        if (scen[i].mapWidth != grid->width() || scen[i].mapHeight != grid->height())
          throw maps::FormatError(vm["scen"].as<std::string>(), i + 2, true,
                                  "scenario map size differs from the map's");
        queries.push_back({grid, scen[i].start, scen[i].goal, "scen " + std::to_string(i)});
      }
    } else if (m.start && m.goal) {
      queries.push_back({grid, *m.start, *m.goal, name});
    } else {
      const double minDistance = vm.count("min-distance") ? vm["min-distance"].as<double>()
                                                          : std::max(grid->width(), grid->height()) / 4.0;
      queries = randomPairs(grid, vm["pairs"].as<std::size_t>(), minDistance, rng);
    }
    title = name + ": " + std::to_string(queries.size()) + " queries";
  }
  if (vm.count("title")) title = vm["title"].as<std::string>();
  if (vm.count("shard")) {
    const auto [i, n] = parseShard(vm["shard"].as<std::string>());
    std::vector<plugin::GridQuery> mine;
    for (std::size_t k = 0; k < queries.size(); ++k)
      if (k % n == i) mine.push_back(queries[k]);
    if (mine.empty()) throw UsageError("--shard " + vm["shard"].as<std::string>() + " holds no query");
    queries = std::move(mine);
    title += " (shard " + vm["shard"].as<std::string>() + ")";
  }

  plugin::GridBenchmarkConfig config;
  config.experimentName = title;
  config.queries = queries;
  config.planners = splitList(vm["planners"].as<std::string>());
  if (experiment) {
    config.planners = experiment->planners;
    config.types = experiment->types;
    config.models = experiment->models;
    config.parameters = experiment->parameters;
  }
  if (vm.count("model"))
    for (const std::string& m : vm["model"].as<std::vector<std::string>>()) {
      const auto eq = m.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == m.size())
        throw UsageError("--model expects NAME=FILE, got '" + m + "'");
      const std::string name = m.substr(0, eq);
      if (experiment &&
          experiment->models.count(name)) {  // overrides the experiment file's model of that name
        config.models[name] = m.substr(eq + 1);
        continue;
      }
      if (!config.models.emplace(name, m.substr(eq + 1)).second)
        throw UsageError("--model " + name + " given twice");
      config.planners.push_back(name);
      config.planners.push_back(name + "_plain");
    }
  config.runsPerQuery = vm["runs"].as<unsigned>();
  config.timeLimit = vm["time"].as<double>();
  config.memoryLimit = vm["memory"].as<double>();
  config.progress = ::isatty(STDOUT_FILENO) != 0;
  const std::string motion = vm["motion-check"].as<std::string>();
  if (motion != "exact" && motion != "sampled") throw UsageError("--motion-check must be exact or sampled");
  config.exactMotions = motion == "exact";
  try {
    config.validate();
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }

  const std::string prefix = vm["output"].as<std::string>();
  const std::filesystem::path dir = std::filesystem::path(prefix).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  config.logFile = prefix + ".log";  // written atomically by runGridBenchmark
  std::cerr << "benchmark: " << title << "; " << config.planners.size() << " planners x " << queries.size()
            << " queries x " << config.runsPerQuery << " runs, " << config.timeLimit << " s limit\n";

  // The first run of every planner on query 0 is drawn.
  std::vector<maps::PathOverlay> paths;
  std::vector<std::string> drawn;
  const auto onPath = [&](const std::string& planner, std::size_t q,
                          const std::vector<maps::WorldPoint>& pts) {
    if (q != 0 || std::find(drawn.begin(), drawn.end(), planner) != drawn.end()) return;
    drawn.push_back(planner);
    const auto it = std::find(config.planners.begin(), config.planners.end(), planner);
    const std::size_t i = static_cast<std::size_t>(it - config.planners.begin());
    paths.push_back({pts, seriesColour(i), planner + (pts.empty() ? " (failed)" : "")});
  };
  const plugin::GridBenchmarkResult result = plugin::runGridBenchmark(config, onPath);
  plugin::writeBenchmarkDatabase(prefix + ".log", prefix + ".db");

  std::ostringstream md;
  md << plugin::summaryMarkdown(title, result.summaries) << "\nMade by: `ompl_dqn benchmark";
  for (const auto& a : givenArgs) md << ' ' << a;
  md << "`\n\n![summary](" << std::filesystem::path(prefix).filename().string() << "_summary.png)\n![paths]("
     << std::filesystem::path(prefix).filename().string() << "_paths.png)\n";
  maps::writeFileAtomically(prefix + ".md", [&](std::ostream& out) { out << md.str(); });
  writeBenchmarkFigure(prefix + "_summary.png", title, result.runs, config.planners);
  maps::RenderOptions r;
  r.paths = paths;
  r.start = queries[0].start;
  r.goal = queries[0].goal;
  r.title = title + " - " + queries[0].label + ", first run of each planner";
  maps::renderPng(*queries[0].grid, prefix + "_paths.png", r);

  std::cout << plugin::summaryMarkdown(title, result.summaries) << "\nwrote " << prefix << ".log, " << prefix
            << ".db, " << prefix << ".md, " << prefix << "_summary.png, " << prefix << "_paths.png\n";
  return 0;
}

}  // namespace ompl_dqn::cli
