#pragma once
/// \file Image.h
/// \brief Images as maps, and the pixel decoders that the ROS reader shares.

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief Decoded 8-bit pixels, row 0 at the top.
struct Image {
  int width{0};                      ///< Pixels a row.
  int height{0};                     ///< Rows.
  int channels{1};                   ///< 1 (grey) or 3 (RGB).
  std::vector<std::uint8_t> pixels;  ///< Row-major, channels interleaved, scaled to 0..255.
};

/// \brief Reads a Netpbm PGM (P2, P5) or PPM (P3, P6) file, or a PNG, into 8-bit pixels.
/// Throws FormatError with the byte offset of the fault.
Image readImage(const std::string& file);

/// \brief Reads an image as a map: a pixel is free when every channel is > 127, else an obstacle.
/// Row 0 of the image is the top of the map (cell y = height - 1 - row). Resolution 1, origin 0.
OccupancyGrid readImageMap(const std::string& file);

}  // namespace ompl_dqn::maps
