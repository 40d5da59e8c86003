#pragma once
/// \file MapFile.h
/// \brief Reads any supported map file, chosen by its extension.

#include <optional>
#include <string>

#include "ompl_dqn/maps/CellFrame.h"
#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/maps/OctoMapProjection.h"

namespace ompl_dqn::maps {

/// \brief A map read from a file, with the start and goal the file names, if it names any.
struct LoadedMap {
  OccupancyGrid grid;         ///< The map.
  std::optional<Cell> start;  ///< Start from the file (OMPL grid text only).
  std::optional<Cell> goal;   ///< Goal from the file (OMPL grid text only).
  std::optional<ZBandUsed> band;  ///< The z band an OctoMap was projected with (OctoMaps only).
  CellFrame cells;                ///< How the file numbers its cells (MovingAI and images: rows from the top).
};

/// \brief Reads \p file by extension: `.bt`/`.ot` (OctoMap, projected with \p projection), `.yaml`/`.yml`
/// (ROS map_server), `.map` (MovingAI), `.txt` (OMPL grid text), `.pgm`/`.ppm`/`.png` (image).
/// For formats other than OctoMap, \p projection's unknownAsFree and inflateRadius still apply.
/// Throws InvalidArgument on an unknown extension.
LoadedMap loadMap(const std::string& file, const OctoMapProjection& projection = {});

/// \brief The extensions loadMap() accepts, for help texts: ".bt .ot .yaml .yml .map .txt .pgm .ppm .png".
const char* supportedMapExtensions();

}  // namespace ompl_dqn::maps
