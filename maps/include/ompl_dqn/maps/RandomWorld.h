#pragma once
/// \file RandomWorld.h
/// \brief The paper's random worlds: W x H cells, N random obstacle cells, start top-left, goal bottom-right.

#include <cstdint>

#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::maps {

/// \brief The paper's map kinds.
struct RandomWorldOptions {
  int width{20};             ///< Cells a row.
  int height{20};            ///< Rows.
  int obstacles{75};         ///< Obstacle cells (the paper: 75 "complex", 40 "simple").
  double resolution{1.0};    ///< Cell side in metres.
  bool solvableOnly{false};  ///< Redraw until the start reaches the goal.
  int maxAttempts{10000};    ///< Redraws before giving up when solvableOnly.
  /// \brief Throws InvalidArgument on sizes < 2, obstacles outside [0, W*H - 2], resolution <= 0.
  void validate() const;
};

/// \brief A random world with its start and goal.
struct RandomWorld {
  OccupancyGrid grid;  ///< The map.
  Cell start;          ///< Top-left: (0, height - 1), as drawn north up.
  Cell goal;           ///< Bottom-right: (width - 1, 0).
  int attempts{1};     ///< Draws it took (more than 1 only when solvableOnly).
};

/// \brief Complex paper maps: 20 x 20, 75 obstacles.
RandomWorldOptions complexWorld();
/// \brief Simple paper maps: 20 x 20, 40 obstacles.
RandomWorldOptions simpleWorld();

/// \brief Draws \p options.obstacles distinct obstacle cells uniformly among all cells but start and goal.
/// Throws InvalidArgument when solvableOnly and no solvable world came in maxAttempts draws.
RandomWorld generateRandomWorld(const RandomWorldOptions& options, Rng& rng);

}  // namespace ompl_dqn::maps
