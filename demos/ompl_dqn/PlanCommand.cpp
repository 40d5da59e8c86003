// ompl_dqn plan: one query on one map with one planner; status, length, time and a picture of the path.

#include <ompl/base/PlannerData.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "Cli.h"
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

int planCommand(const std::vector<std::string>& args) {
  po::options_description o("Options");
  o.add_options()("model", po::value<std::string>(), "model file from ompl_dqn train (for the DQN planner)")(
      "map", po::value<std::string>(), "map file (.bt .ot .yaml .map .txt .pgm .ppm .png)")(
      "random", po::value<int>(),
      "instead of --map: a random SIZE x SIZE world with this many obstacle cells")(
      "size", po::value<int>()->default_value(20), "side of the random world")(
      "seed", po::value<std::uint64_t>()->default_value(1),
      "seed of the random world (solvable worlds only)")("start", po::value<std::string>(),
                                                         "start cell X,Y (random worlds: top-left)")(
      "goal", po::value<std::string>(), "goal cell X,Y (random worlds: bottom-right)")(
      "planner", po::value<std::string>()->default_value("DQN"), "DQN, or any benchmark planner")(
      "plain", po::bool_switch(), "DQN without safeguards: the paper's plain greedy policy")(
      "fallback", po::value<std::string>()->default_value("none"), "DQN/GridGreedy fallback: none or search")(
      "time", po::value<double>()->default_value(1.0), "time limit, seconds")(
      "png", po::value<std::string>(), "write a picture of the map and the path")(
      "compare", po::bool_switch(), "draw the optimal (GridAStar) path too");
  o.add(projectionOptions());
  po::variables_map vm;
  if (!parse(
          "plan",
          "--model FILE (--map FILE | --random N --seed S) [--start X,Y --goal X,Y] [--png FILE] [--compare]",
          o, {}, args, vm))
    return 0;
  if (vm.count("map") == vm.count("random")) throw UsageError("give exactly one of --map FILE or --random N");
  if (vm.count("start") != vm.count("goal")) throw UsageError("--start and --goal go together");
  const std::string plannerName = vm["planner"].as<std::string>();
  if (plannerName == "DQN" && !vm.count("model")) throw UsageError("the DQN planner needs --model FILE");
  const std::vector<std::string> known = plugin::plannerNames();
  if (plannerName != "DQN" && std::find(known.begin(), known.end(), plannerName) == known.end()) {
    std::string list = "DQN";
    for (const std::string& n : known) list += ", " + n;
    throw UsageError("--planner: unknown planner '" + plannerName + "' (known: " + list + ")");
  }
  const std::string fallback = vm["fallback"].as<std::string>();
  if (fallback != "none" && fallback != "search") throw UsageError("--fallback must be none or search");

  std::shared_ptr<maps::OccupancyGrid> grid;
  std::optional<maps::Cell> start, goal;
  std::string title;
  if (vm.count("random")) {
    maps::RandomWorldOptions opt;
    opt.width = opt.height = vm["size"].as<int>();
    opt.obstacles = vm["random"].as<int>();
    opt.solvableOnly = true;
    try {
      opt.validate();
    } catch (const maps::InvalidArgument& e) {
      throw UsageError(e.what());
    }
    maps::Rng rng(vm["seed"].as<std::uint64_t>());
    maps::RandomWorld w = maps::generateRandomWorld(opt, rng);
    grid = std::make_shared<maps::OccupancyGrid>(std::move(w.grid));
    start = w.start;
    goal = w.goal;
    title = "random world, " + std::to_string(opt.obstacles) + " obstacles, seed " +
            std::to_string(vm["seed"].as<std::uint64_t>());
  } else {
    maps::LoadedMap m = maps::loadMap(vm["map"].as<std::string>(), projectionFrom(vm));
    grid = std::make_shared<maps::OccupancyGrid>(std::move(m.grid));
    start = m.start;
    goal = m.goal;
    title = std::filesystem::path(vm["map"].as<std::string>()).filename().string();
  }
  if (vm.count("start")) {
    start = parseCell("start", vm["start"].as<std::string>());
    goal = parseCell("goal", vm["goal"].as<std::string>());
  }
  if (!start || !goal) throw UsageError("this map names no start and goal: give --start X,Y --goal X,Y");

  auto ss = plugin::makeGridSetup(grid, *start, *goal);
  const auto si = ss->getSpaceInformation();
  ompl::base::PlannerPtr planner =
      plannerName == "DQN"
          ? plugin::makeDqnPlanner("DQN", vm["model"].as<std::string>(), vm["plain"].as<bool>(), si)
          : plugin::makePlanner(plannerName, si);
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
    std::cout << "length " << std::setprecision(2) << path.length() << " m";
    if (optimal.solved())
      std::cout << ", optimal " << optimal.length * grid->resolution() << " m (ratio " << std::setprecision(3)
                << path.length() / (optimal.length * grid->resolution()) << ")";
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
    r.goal = goal;
    r.title = title + " - " + planner->getName() + ": " + status.asString();
    maps::renderPng(*grid, vm["png"].as<std::string>(), r);
    std::cout << "wrote " << vm["png"].as<std::string>() << "\n";
  }
  return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 3;
}

}  // namespace ompl_dqn::cli
