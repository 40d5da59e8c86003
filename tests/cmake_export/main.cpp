// Plans on a paper world with the installed GridAStar and checks the optimal length.
#include <ompl_dqn/maps/GridSearch.h>
#include <ompl_dqn/maps/RandomWorld.h>
#include <ompl_dqn/plugin/GridAStar.h>
#include <ompl_dqn/plugin/GridSetup.h>

#include <cmath>
#include <iostream>

int main() {
  ompl_dqn::maps::Rng rng(4);
  auto options = ompl_dqn::maps::complexWorld();
  options.solvableOnly = true;
  auto world = ompl_dqn::maps::generateRandomWorld(options, rng);
  const double optimal = ompl_dqn::maps::dijkstra(world.grid, world.start, world.goal).length;
  auto ss = ompl_dqn::plugin::makeGridSetup(std::make_shared<ompl_dqn::maps::OccupancyGrid>(world.grid),
                                            world.start, world.goal);
  ss->setPlanner(std::make_shared<ompl_dqn::plugin::GridAStar>(ss->getSpaceInformation()));
  if (ss->solve(1.0) != ompl::base::PlannerStatus::EXACT_SOLUTION) return 1;
  const double length = ss->getSolutionPath().length();
  std::cout << "downstream: length " << length << ", optimal " << optimal << "\n";
  return std::abs(length - optimal) < 1e-9 ? 0 : 1;
}
