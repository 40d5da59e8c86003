#pragma once
/// \file EpisodeSource.h
/// \brief Where a training episode happens: which map (the pool, a fresh random world, a real OctoMap map)
/// and which start and goal (the paper's corners, one of the four diagonals, or a reachable pair over free
/// space within the curriculum's distance).

#include <optional>
#include <vector>

#include "ompl_dqn/learning/TrainerConfig.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/maps/Random.h"
#include "ompl_dqn/maps/RandomWorld.h"

namespace ompl_dqn::learning {

/// \brief A map and a start-goal pair on it. The map is owned by the EpisodeSource that made it and stays
/// valid until its next call of next().
struct EpisodeSetting {
  const maps::OccupancyGrid* grid{nullptr};  ///< The map.
  maps::Cell start;                          ///< Start cell (free).
  maps::Cell goal;                           ///< Goal cell (free, reachable from start).
};

/// \brief Draws the map and the start-goal pair of each training episode from the run's engine.
class EpisodeSource {
 public:
  /// \brief Prepares the maps of \p config: the pool is generated from its own engine, written as OctoMap
  /// .bt files beside the output and read back through the projection path that real maps take; the real
  /// maps are read.
  explicit EpisodeSource(const TrainerConfig& config);
  /// \brief The setting of episode \p episode (0-based), drawn from \p rng; nothing when the drawn map has
  /// no two connected free cells within the distance limits.
  std::optional<EpisodeSetting> next(int episode, maps::Rng& rng);

 private:
  const maps::OccupancyGrid& drawMap(maps::Rng& rng);
  bool drawPair(const maps::OccupancyGrid& grid, int episode, maps::Rng& rng, maps::Cell& start,
                maps::Cell& goal);

  const TrainerConfig& config_;
  std::vector<maps::OccupancyGrid> pool_, real_;
  maps::RandomWorld fresh_;
  maps::GridSearch search_;
};

}  // namespace ompl_dqn::learning
