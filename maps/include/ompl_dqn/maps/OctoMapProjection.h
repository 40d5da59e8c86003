#pragma once
/// \file OctoMapProjection.h
/// \brief OctoMap `.bt` / `.ot` files projected to 2D grids, and grids written as OctoMap `.bt` files.
///
/// OctoMap types stay out of this header: maps links OctoMap privately.

#include <limits>
#include <string>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief The largest robot radius OctoMapProjection::inflateRadius accepts, metres (kMaxResolution).
inline constexpr double kMaxInflateRadius = 1e3;

/// \brief How a 3D occupancy tree becomes a 2D grid.
struct OctoMapProjection {
  /// \brief Lower end of the z band in metres (inclusive).
  double zmin{-std::numeric_limits<double>::infinity()};
  /// \brief Upper end of the z band in metres (exclusive).
  double zmax{std::numeric_limits<double>::infinity()};
  /// \brief Treat never-observed cells as free instead of as obstacles.
  bool unknownAsFree{false};
  /// \brief Robot radius in metres by which obstacles are inflated (0: none).
  double inflateRadius{0.0};
  /// \brief Throws InvalidArgument when zmin >= zmax, inflateRadius is outside [0, kMaxInflateRadius] or a
  /// value is NaN.
  void validate() const;
};

/// \brief Reads an OctoMap `.bt` (binary OcTree) or `.ot` (any tree; must be an OcTree) file and projects it.
///
/// The grid has the tree's resolution; its cells align with the tree's voxels. A cell is Occupied if any
/// occupied leaf whose z extent overlaps [zmin, zmax) covers it, Free if only free leaves do, Unknown
/// otherwise (then made Free when unknownAsFree), and finally inflated by inflateRadius.
/// Throws FileError / FormatError naming the file on any fault.
OccupancyGrid readOctoMap(const std::string& file, const OctoMapProjection& projection = {});

/// \brief How a grid is written as an OctoMap tree.
struct OctoMapExport {
  /// \brief Height in metres of the voxel column written for every cell (at least one voxel).
  double columnHeight{1.0};
  /// \brief z of the bottom of the columns.
  double floorZ{0.0};
};

/// \brief Writes \p grid as a binary OctoMap `.bt` file of the grid's resolution: obstacle cells become
/// columns of occupied voxels, free cells columns of free voxels, unknown cells stay unknown. Projecting it
/// with a band that meets the columns gives the grid back. Written atomically.
void writeOctoMap(const OccupancyGrid& grid, const std::string& file, const OctoMapExport& options = {});

/// \brief Where Debian's liboctomap-dev installs OctoMap's example scan geb079.bt.
///
/// Searches the package's documented location (and \c OMPL_DQN_OCTOMAP_DATA when set); throws FileError
/// with an install hint when the file is missing.
std::string findGeb079();

}  // namespace ompl_dqn::maps
