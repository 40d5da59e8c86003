#pragma once
/// \file EpisodeSource.h
/// \brief Where a training episode happens: which map (the pool, a fresh random world, a real OctoMap map)
/// and which start and goal (the paper's corners, one of the four diagonals, or a reachable pair over free
/// space within the curriculum's distance).

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ompl_dqn/learning/MapMixture.h"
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

/// \brief The engine the pool of the run with seed \p seed is generated from (its own, not the run's).
maps::Rng poolEngine(std::uint64_t seed);

/// \brief Draws the map and the start-goal pair of each training episode from the run's engine.
class EpisodeSource {
 public:
  /// \brief Prepares the maps of \p config: the pool (random worlds, or with the general map set the
  /// mixture's generated maps) is generated from its own engine, written as OctoMap .bt files beside the
  /// output and read back through the projection path that real maps take; the real maps and the user's
  /// maps are read (and checked) first, so a bad file stops the run before anything is written. Stops early
  /// (with fewer pool maps) when \p stop becomes true.
  explicit EpisodeSource(const TrainerConfig& config, const std::atomic<bool>* stop = nullptr);
  /// \brief The setting of episode \p episode (0-based), drawn from \p rng; nothing when the drawn map has
  /// no two connected free cells within the distance limits.
  std::optional<EpisodeSetting> next(int episode, maps::Rng& rng);
  /// \brief The general map set's mixture (nullptr with the paper's map set).
  const MapMixture* mixture() const { return mixture_.get(); }
  /// \brief What was read, for the log: maps per family of the pool and the user's files with their sizes.
  std::string summary() const;
  /// \brief How every map the run reads was projected, a (source, description) pair each: the generated
  /// pool's band, geb079's, each user and OctoMap file's (maps::describeProjection). Nothing for random worlds
  /// drawn afresh in memory (they never pass through a projection).
  std::vector<std::pair<std::string, std::string>> projections() const;

 private:
  const maps::OccupancyGrid& drawMap(maps::Rng& rng);
  bool drawPair(const maps::OccupancyGrid& grid, int episode, maps::Rng& rng, maps::Cell& start,
                maps::Cell& goal);
  void makeGeneralPool(const std::string& dir, const std::atomic<bool>* stop);

  const TrainerConfig& config_;
  std::unique_ptr<MapMixture> mixture_;
  std::vector<maps::OccupancyGrid> pool_, real_;
  std::vector<std::string> poolFamilies_;  // family of each pool map (general map set)
  std::vector<std::string> realProjections_;  // how each of real_ was projected
  maps::RandomWorld fresh_;
  maps::GridSearch search_;
};

}  // namespace ompl_dqn::learning
