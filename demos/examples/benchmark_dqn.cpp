// The learned planner in OMPL's own benchmark harness, beside RRTConnect.
//
//   benchmark_dqn MODEL MAP SX SY GX GY LOG
//
// Writes LOG in OMPL's benchmark format: `ompl_benchmark_statistics LOG -d results.db` turns it into a
// database that Planner Arena reads.
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl_dqn/maps/MapFile.h>
#include <ompl_dqn/plugin/DQNPlanner.h>
#include <ompl_dqn/plugin/GridSetup.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 8) {
    std::cerr << "usage: benchmark_dqn MODEL MAP SX SY GX GY LOG\n";
    return 2;
  }
  try {
    auto grid = std::make_shared<ompl_dqn::maps::OccupancyGrid>(ompl_dqn::maps::loadMap(argv[2]).grid);
    const ompl_dqn::maps::Cell start{std::atoi(argv[3]), std::atoi(argv[4])},
        goal{std::atoi(argv[5]), std::atoi(argv[6])};
    ompl::geometric::SimpleSetupPtr ss = ompl_dqn::plugin::makeGridSetup(grid, start, goal);

    ompl::tools::Benchmark benchmark(*ss, "DQN vs RRTConnect");
    benchmark.addPlanner(std::make_shared<ompl::geometric::RRTConnect>(ss->getSpaceInformation()));
    auto dqn = std::make_shared<ompl_dqn::plugin::DQNPlanner>(ss->getSpaceInformation());
    dqn->setModel(argv[1]);  // the Benchmark calls clear() before every run; the model stays loaded
    benchmark.addPlanner(dqn);

    ompl::tools::Benchmark::Request request(/*maxTime=*/1.0, /*maxMem=*/1024.0, /*runCount=*/20);
    request.displayProgress = false;
    benchmark.benchmark(request);
    if (!benchmark.saveResultsToFile(argv[7]))
      throw std::runtime_error(std::string(argv[7]) + ": cannot write");
    std::cout << "wrote " << argv[7] << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "benchmark_dqn: " << e.what() << "\n";
    return 1;
  }
}
