#pragma once
/// \file MovingAI.h
/// \brief MovingAI benchmark maps (`.map`) and scenarios (`.scen`), https://movingai.com/benchmarks/.

#include <cstddef>
#include <string>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief Reads a MovingAI `.map` (`type octile`, `height`, `width`, `map`, then rows).
///
/// `.`, `G` and `S` are free, every other terrain (`@`, `O`, `T`, `W`) an obstacle. The file's first row is
/// the top of the map: cell y = height - 1 - row, so figures look like the file. Resolution 1, origin 0.
OccupancyGrid readMovingAIMap(const std::string& file);

/// \brief One scenario line: start, goal and the optimal length the file states.
struct Scenario {
  int bucket{0};              ///< The file's bucket number.
  std::string map;            ///< The map name the line gives.
  int mapWidth{0};            ///< Map width the line gives.
  int mapHeight{0};           ///< Map height the line gives.
  Cell start;                 ///< Start, in this project's cells (y flipped as in readMovingAIMap).
  Cell goal;                  ///< Goal, in this project's cells.
  double optimalLength{0.0};  ///< Optimal octile length stated by the file, in cells.
  std::size_t line{0};        ///< Its line in the file (from 1), for messages about it.
};

/// \brief Reads a MovingAI `.scen` file (`version 1` header, nine tab-separated fields a line).
std::vector<Scenario> readMovingAIScenarios(const std::string& file);

}  // namespace ompl_dqn::maps
