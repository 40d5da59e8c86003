// ompl_dqn plan: one query on one map with one planner; status, length, time and a picture of the path.

#include <ompl/base/PlannerData.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <tuple>

#include "Cli.h"
#include "DefaultModel.h"
#include "Figures.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/plugin/DQNPlanner.h"
#include "ompl_dqn/plugin/GridSetup.h"
#include "ompl_dqn/plugin/PlannerFactory.h"

namespace ompl_dqn::cli {

namespace {

constexpr long long kMaxWorldSide = 2000;  // --size

// "ratio R" of a solution against the grid optimum: n/a for approximate solutions (they end elsewhere); a
// query whose start and goal share a cell has optimum 0, and a path of length 0 there is optimal (ratio 1).
std::string lengthRatio(double length, double optimal, bool exact) {
  if (!exact) return "n/a, approximate";
  if (optimal == 0.0) return length == 0.0 ? "1.000" : "n/a, the optimum is 0";
  std::ostringstream s;
  s << std::fixed << std::setprecision(3) << length / optimal;
  return s.str();
}

}  // namespace

int planCommand(const std::vector<std::string>& args) {
  po::options_description o("Options");
  o.add_options()("model", po::value<std::string>(),
                  "model file from ompl_dqn train for the DQN planner, or a shipped model: default (the "
                  "default: $OMPL_DQN_MODEL, else the shipped models/default.model) or fast "
                  "(models/fast.model, no window prior: a cheaper step, longer paths)")(
      "map", po::value<std::string>(), "map file (.bt .ot .yaml .map .txt .pgm .ppm .png)");
  addRanged<long long>(o, "random", 0, kMaxWorldSide * kMaxWorldSide, std::nullopt,
                       "instead of --map: a random SIZE x SIZE world with this many obstacle cells");
  addRanged<long long>(o, "size", 2, kMaxWorldSide, 20, "side of the random world");
  addRanged<long long>(o, "seed", 0, std::numeric_limits<long long>::max(), 1,
                       "seed of the random world (solvable worlds only)");
  o.add_options()("planner", po::value<std::string>()->default_value("DQN"), "DQN, or any benchmark planner")(
      "plain", po::bool_switch(), "DQN without safeguards: the paper's plain greedy policy")(
      "fallback", po::value<std::string>()->default_value("none"), "DQN/GridGreedy fallback: none or search");
  addRanged<double>(o, "time", 0.001, 86400.0, 1.0, "time limit, seconds");
  o.add_options()("png", po::value<std::string>(), "write a picture of the map and the path (FILE.png)")(
      "compare", po::bool_switch(), "draw the optimal (GridAStar) path too");
  o.add(queryOptions());
  o.add(projectionOptions());
  po::variables_map vm;
  if (!parse("plan",
             "[--model FILE] (--map FILE | --random N --seed S) [--start X,Y --goal X,Y | --start-m X,Y "
             "--goal-m X,Y] [--png FILE] [--compare]",
             o, {}, args, vm))
    return 0;
  if (vm.count("map") == vm.count("random")) throw UsageError("give exactly one of --map FILE or --random N");
  const QueryOption query = queryFrom(vm);
  std::string plannerName = vm["planner"].as<std::string>();
  if (lowerCase(plannerName) == "dqn") {
    plannerName = "DQN";
  } else if (const auto canonical = plugin::canonicalPlannerName(plannerName)) {
    plannerName = *canonical;
  } else {
    throw UsageError("--planner: unknown planner '" + plannerName + "' (known: DQN, " +
                     plugin::knownPlannerList() + "; names are matched case-insensitively)");
  }
  const std::string fallback = vm["fallback"].as<std::string>();
  if (fallback != "none" && fallback != "search") throw UsageError("--fallback must be none or search");
  if (vm.count("png")) {
    const std::string png = vm["png"].as<std::string>();
    std::string ext = std::filesystem::path(png).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (ext != ".png")
      throw UsageError("--png writes a PNG picture: its name must end in .png, got '" + png + "'");
    checkOutputFile("--png", png);
  }

  std::shared_ptr<maps::OccupancyGrid> grid;
  maps::CellFrame frame;
  std::optional<maps::Cell> start, goal;
  std::string title;
  if (vm.count("random")) {
    maps::RandomWorldOptions opt;
    opt.width = opt.height = static_cast<int>(vm["size"].as<long long>());
    if (vm["random"].as<long long>() > static_cast<long long>(opt.width) * opt.height - 2)
      throw UsageError("--random must be in [0, SIZE x SIZE - 2] = [0, " +
                       std::to_string(static_cast<long long>(opt.width) * opt.height - 2) + "]");
    opt.obstacles = static_cast<int>(vm["random"].as<long long>());
    opt.solvableOnly = true;
    try {
      opt.validate();
    } catch (const maps::InvalidArgument& e) {
      throw UsageError(e.what());
    }
    maps::Rng rng(static_cast<std::uint64_t>(vm["seed"].as<long long>()));
    maps::RandomWorld w = maps::generateRandomWorld(opt, rng);
    grid = std::make_shared<maps::OccupancyGrid>(std::move(w.grid));
    start = w.start;
    goal = w.goal;
    title = "random world, " + std::to_string(opt.obstacles) + " obstacles, seed " +
            std::to_string(static_cast<std::uint64_t>(vm["seed"].as<long long>()));
  } else {
    maps::LoadedMap m = maps::loadMap(vm["map"].as<std::string>(), projectionFrom(vm));
    reportProjection(vm["map"].as<std::string>(), m);
    grid = std::make_shared<maps::OccupancyGrid>(std::move(m.grid));
    frame = m.cells;
    start = m.start;
    goal = m.goal;
    title = std::filesystem::path(vm["map"].as<std::string>()).filename().string();
  }
  if (!vm.count("map")) frame.height = grid->height();
  if (const auto given = query.on(*grid, frame)) std::tie(start, goal) = *given;
  if (!start || !goal)
    throw UsageError(
        "this map names no start and goal: give --start X,Y --goal X,Y (cells) or --start-m X,Y "
        "--goal-m X,Y (metres)");
  checkEndpoints(*grid, frame, *start, *goal,
                 vm.count("map") ? vm["map"].as<std::string>() : std::string("plan"));
  std::cout << "start " << cellText(*grid, frame, *start) << ", goal " << cellText(*grid, frame, *goal)
            << " (" << frame.describe() << ")\n";

  auto ss = plugin::makeGridSetup(grid, *start, *goal);
  const auto si = ss->getSpaceInformation();
  ompl::base::PlannerPtr planner;
  if (plannerName == "DQN") {
    const std::string model =
        vm.count("model") ? modelArgument(vm["model"].as<std::string>()) : defaultModelFile();
    std::cout << "model: " << model << "\n";
    planner = plugin::makeDqnPlanner("DQN", model, vm["plain"].as<bool>(), si);
  } else {
    planner = plugin::makePlanner(plannerName, si);
  }
  if (planner->params().hasParam("fallback")) planner->params().setParam("fallback", fallback);
  ss->setPlanner(planner);
  ss->setup();
  const auto t0 = std::chrono::steady_clock::now();
  const ompl::base::PlannerStatus status = ss->solve(vm["time"].as<double>());
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const maps::SearchResult optimal = maps::dijkstra(*grid, *start, *goal);

  std::cout << planner->getName() << ": " << status.asString() << " in " << std::fixed << std::setprecision(3)
            << ms << " ms\n";
  std::vector<maps::PathOverlay> paths;
  if (ss->haveSolutionPath()) {
    const auto& path = ss->getSolutionPath();
    std::cout << "length " << std::setprecision(2) << path.length() << " m ("
              << path.length() / grid->resolution() << " cells)";
    if (optimal.solved())
      std::cout << ", optimal " << optimal.length * grid->resolution() << " m (" << optimal.length
                << " cells; ratio "
                << lengthRatio(path.length(), optimal.length * grid->resolution(),
                               status == ompl::base::PlannerStatus::EXACT_SOLUTION)
                << ")";
    std::cout << ", valid " << (path.check() ? "yes" : "no") << "\n";
    maps::PathOverlay p{{}, {0.85, 0.1, 0.1}, planner->getName()};
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
      p.points.push_back(plugin::toWorld(path.getState(i)));
    paths.push_back(std::move(p));
  }
  ompl::base::PlannerData data(si);
  planner->getPlannerData(data);
  for (const auto& [k, v] : data.properties)
    std::cout << "  " << k.substr(0, k.rfind(' ')) << ": " << v << "\n";
  if (vm.count("png")) {
    if (vm["compare"].as<bool>() && optimal.solved()) {
      maps::PathOverlay best{{}, {0.1, 0.45, 0.9}, "optimal (GridAStar)"};
      for (const maps::Cell& c : optimal.path) best.points.push_back(grid->cellCenter(c));
      paths.insert(paths.begin(), std::move(best));
    }
    maps::RenderOptions r;
    r.paths = paths;
    r.start = start;
    r.cells = frame.convention;
    r.goal = goal;
    r.title = title + " - " + planner->getName() + ": " + status.asString();
    maps::renderPng(*grid, vm["png"].as<std::string>(), r);
    std::cout << "wrote " << vm["png"].as<std::string>() << "\n";
  }
  const bool exact = status == ompl::base::PlannerStatus::EXACT_SOLUTION;
  const auto stoppedProperty = data.properties.find("stopped BOOLEAN");
  const bool stopped = status == ompl::base::PlannerStatus::TIMEOUT ||
                       (stoppedProperty != data.properties.end() && stoppedProperty->second == "1");
  if (!exact && !optimal.solved())
    std::cerr << "note: no path joins start and goal on this grid (GridDijkstra proves it)\n";
  else if (!exact && stopped)
    std::cerr << "note: the time limit (--time " << shortestDecimal(vm["time"].as<double>())
              << " s) ended the search before it reached the goal; a path exists (" << std::fixed
              << std::setprecision(2) << optimal.length * grid->resolution()
              << " m at best): raise --time to let it finish\n";
  else if (!exact && fallback == "none" && planner->params().hasParam("fallback"))
    std::cerr
        << "note: a path exists (" << std::fixed << std::setprecision(2)
        << optimal.length * grid->resolution()
        << " m at best) that the rollout did not reach; --fallback search (the complete mode) finds one "
           "whenever one exists\n";
  return exact ? 0 : 3;
}

}  // namespace ompl_dqn::cli
