// Drop the learned planner into your own SimpleSetup.
//
//   plan_with_dqn MODEL MAP SX SY GX GY
//
// MODEL is a file written by `ompl_dqn train`; MAP any map ompl_dqn reads (.bt, .yaml, .map, .txt, .png,
// ...); the start and goal are cells (column, row). Prints the DQN path beside the optimal one from
// GridAStar.
#include <ompl_dqn/maps/MapFile.h>
#include <ompl_dqn/plugin/DQNPlanner.h>
#include <ompl_dqn/plugin/GridAStar.h>
#include <ompl_dqn/plugin/GridSetup.h>

#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 7) {
    std::cerr << "usage: plan_with_dqn MODEL MAP SX SY GX GY\n";
    return 2;
  }
  try {
    // 1. A grid from any supported map file, and a SimpleSetup over it: 2D states in metres, the grid as
    //    validity checker, exact motion checking on cells.
    auto grid = std::make_shared<ompl_dqn::maps::OccupancyGrid>(ompl_dqn::maps::loadMap(argv[2]).grid);
    const ompl_dqn::maps::Cell start{std::atoi(argv[3]), std::atoi(argv[4])},
        goal{std::atoi(argv[5]), std::atoi(argv[6])};
    ompl::geometric::SimpleSetupPtr ss = ompl_dqn::plugin::makeGridSetup(grid, start, goal);

    // 2. The learned planner, configured like any OMPL planner through its parameters.
    auto dqn = std::make_shared<ompl_dqn::plugin::DQNPlanner>(ss->getSpaceInformation());
    dqn->params().setParam("model", argv[1]);      // loaded once, here
    dqn->params().setParam("fallback", "search");  // complete: falls back to a Q-guided search
    ss->setPlanner(dqn);
    const ompl::base::PlannerStatus status = ss->solve(1.0);
    std::cout << "DQN: " << status.asString();
    if (ss->haveExactSolutionPath()) std::cout << ", length " << ss->getSolutionPath().length() << " m";
    std::cout << "\n";

    // 3. The same problem with an optimal grid planner, for comparison.
    ss->clear();
    ss->setPlanner(std::make_shared<ompl_dqn::plugin::GridAStar>(ss->getSpaceInformation()));
    if (ss->solve(1.0) == ompl::base::PlannerStatus::EXACT_SOLUTION)
      std::cout << "GridAStar (optimal): length " << ss->getSolutionPath().length() << " m\n";
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "plan_with_dqn: " << e.what() << "\n";
    return 1;
  }
}
