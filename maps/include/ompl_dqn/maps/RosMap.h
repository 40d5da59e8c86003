#pragma once
/// \file RosMap.h
/// \brief ROS map_server maps: a YAML file naming an image (PGM, PPM or PNG).

#include <string>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief Reads a map_server YAML file and its image.
///
/// Follows map_server: `image` (relative to the YAML file), `resolution`, `origin: [x, y, yaw]`, `negate`,
/// `occupied_thresh`, `free_thresh`, `mode` (trinary, scale or raw). Image row 0 is the top of the map, so
/// cell y = height - 1 - row. Only yaw 0 is supported. Throws FormatError / FileError naming the file.
OccupancyGrid readRosMap(const std::string& yamlFile);

/// \brief Writes \p grid as map_saver does: `BASE.yaml` and `BASE.pgm` (free 254, occupied 0, unknown 205),
/// for \p yamlFile = `BASE.yaml`. Both files are written atomically.
void writeRosMap(const OccupancyGrid& grid, const std::string& yamlFile);

}  // namespace ompl_dqn::maps
