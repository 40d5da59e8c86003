#pragma once
/// \file OmplGridText.h
/// \brief The 2D grid text format of OMPL's tests (tests/resources/env1.txt).

#include <string>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief A grid with the start and goal cells the file names.
struct GridProblem {
  OccupancyGrid grid;  ///< The map.
  Cell start;          ///< Start cell.
  Cell goal;           ///< Goal cell.
};

/// \brief Reads `discretization(cells): W H`, `start(cells): X Y`, `end(cells): X Y` and `environment:`
/// followed by W * H values 0 (free) or 1 (obstacle).
///
/// As in OMPL's loader, the values are read x-major: the first H values are column x = 0 (y = 0..H-1),
/// so a value's line is its x. Resolution 1, origin 0.
GridProblem readOmplGridText(const std::string& file);

}  // namespace ompl_dqn::maps
