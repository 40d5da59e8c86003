#pragma once
/// \file MapMixture.h
/// \brief The general training map set: what users ask. Generated families (maps/MapFamilies.h) at sides
/// drawn in [16, maxSide], OctoMap's scan geb079 (crops in the 8 symmetries, when the file is installed) and
/// the user's files. The training pool and the validation set are both drawn from it, from their own engines.

#include <memory>
#include <string>
#include <vector>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/TrainerConfig.h"
#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::learning {

/// \brief The z band of geb079's projection, metres.
inline constexpr double kGeb079Zmin = 0.08, kGeb079Zmax = 1.04;

/// \brief A map of the mixture and the family it comes from (random, rooms, mazes, corridors, offices,
/// geb079 or user).
struct MixtureMap {
  std::shared_ptr<const maps::OccupancyGrid> grid;  ///< The map (shared: user maps are drawn many times).
  std::string family;                               ///< Family name.
  std::string file;                                 ///< The user's file (user maps only).
  std::string projection{};  ///< How the file was projected (maps::describeProjection; user maps only).
};

/// \brief The general map set of a training run.
class MapMixture {
 public:
  /// \brief Reads the user's files (maps::loadMap, with the run's projection) and geb079 when it is
  /// installed. Throws maps::MapError naming the file when one is missing, corrupt, smaller than 2 cells a
  /// side or without two connected free cells.
  explicit MapMixture(const TrainingMaps& maps);
  /// \brief A generated map: a family drawn uniformly (geb079 among them when installed) at sides drawn in
  /// [16, maxSide] (random densities in [0.05, 0.35], corridor widths 1..3), or a crop of geb079 of sides in
  /// [32, 96] (its own side where it is smaller) in one of the 8 symmetries; with maxRefine > 1, at k x k
  /// cells a cell, k drawn in [1, maxRefine] (TrainingMaps::maxRefine).
  MixtureMap drawGenerated(maps::Rng& rng) const;
  /// \brief With probability userShare one of the user's maps (uniformly), else drawGenerated().
  MixtureMap draw(maps::Rng& rng) const;
  /// \brief The user's maps, in the order given.
  const std::vector<MixtureMap>& userMaps() const { return user_; }
  /// \brief How geb079 was projected ("" when it is not installed).
  const std::string& geb079Projection() const { return geb079Projection_; }
  /// \brief Whether geb079 was read.
  bool hasGeb079() const { return geb079_ != nullptr; }
  /// \brief Family names the mixture can draw, in a fixed order (the generated ones, geb079, user).
  std::vector<std::string> families() const;

 private:
  const TrainingMaps& config_;
  std::vector<MixtureMap> user_;
  std::shared_ptr<const maps::OccupancyGrid> geb079_;
  std::string geb079Projection_;
  int refineMax_{1};                                                       // maxRefine within maxSide / 16
  std::vector<std::shared_ptr<const maps::OccupancyGrid>> geb079Refined_;  // geb079 at k x k a cell, k = 1..
};

}  // namespace ompl_dqn::learning
