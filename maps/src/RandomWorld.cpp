#include "ompl_dqn/maps/RandomWorld.h"

#include <string>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::maps {

void RandomWorldOptions::validate() const {
  if (width < 2 || height < 2)
    throw InvalidArgument("random world: size must be at least 2 x 2, got " + std::to_string(width) + " x " +
                          std::to_string(height));
  const long cells = static_cast<long>(width) * height;
  if (obstacles < 0 || obstacles > cells - 2)
    throw InvalidArgument("random world: obstacles must be in [0, " + std::to_string(cells - 2) + "], got " +
                          std::to_string(obstacles));
  if (!(resolution > 0.0)) throw InvalidArgument("random world: resolution must be positive");
  if (maxAttempts < 1) throw InvalidArgument("random world: maxAttempts must be at least 1");
}

RandomWorldOptions complexWorld() { return RandomWorldOptions{}; }

RandomWorldOptions simpleWorld() {
  RandomWorldOptions o;
  o.obstacles = 40;
  return o;
}

RandomWorld generateRandomWorld(const RandomWorldOptions& options, Rng& rng) {
  options.validate();
  RandomWorld world;
  world.start = {0, options.height - 1};
  world.goal = {options.width - 1, 0};
  GridSearch search;
  // Candidate cells: all but start and goal. A partial Fisher-Yates shuffle picks the obstacles.
  std::vector<int> candidates;
  for (int attempt = 1; attempt <= options.maxAttempts; ++attempt) {
    world.grid = OccupancyGrid(options.width, options.height, options.resolution);
    candidates.clear();
    for (std::size_t i = 0; i < world.grid.size(); ++i) {
      const Cell c = world.grid.cellOf(i);
      if (c != world.start && c != world.goal) candidates.push_back(static_cast<int>(i));
    }
    for (int k = 0; k < options.obstacles; ++k) {
      const std::size_t j = k + uniformBelow(rng, candidates.size() - k);
      std::swap(candidates[k], candidates[j]);
      world.grid.set(world.grid.cellOf(candidates[k]), CellState::Occupied);
    }
    world.attempts = attempt;
    if (!options.solvableOnly || search.astar(world.grid, world.start, world.goal).solved()) return world;
  }
  throw InvalidArgument("random world: no solvable " + std::to_string(options.width) + " x " +
                        std::to_string(options.height) + " world with " + std::to_string(options.obstacles) +
                        " obstacles in " + std::to_string(options.maxAttempts) + " draws");
}

}  // namespace ompl_dqn::maps
