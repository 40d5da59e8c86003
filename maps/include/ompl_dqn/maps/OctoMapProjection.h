#pragma once
/// \file OctoMapProjection.h
/// \brief OctoMap `.bt` / `.ot` files projected to 2D grids, and grids written as OctoMap `.bt` files.
///
/// OctoMap types stay out of this header: maps links OctoMap privately.

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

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
  /// \brief When neither zmin nor zmax is set (both infinite): find the floor in the tree and use the band
  /// [top of the floor, top of the floor + robotHeight) (detectFloorBand()); a tree without a floor is
  /// projected over its whole height. Off by default; the command line turns it on unless --zmin/--zmax
  /// are given.
  bool detectFloor{false};
  /// \brief Height of the robot above the floor, metres, for detectFloor (in (0, kMaxInflateRadius]).
  double robotHeight{1.0};
  /// \brief Throws InvalidArgument when zmin >= zmax, inflateRadius is outside [0, kMaxInflateRadius] or a
  /// value is NaN.
  void validate() const;
};

/// \brief The z band a projection used, as readOctoMap() reports it.
struct ZBandUsed {
  double zmin{-std::numeric_limits<double>::infinity()};  ///< Lower end, metres (inclusive).
  double zmax{std::numeric_limits<double>::infinity()};   ///< Upper end, metres (exclusive).
  bool floorDetected{false};  ///< The band came from a detected floor (OctoMapProjection::detectFloor).
  double floorTop{0.0};       ///< The floor's top, metres (when floorDetected).
  std::size_t known{0};       ///< Cells of the grid observed in the band (free or occupied) before inflation.
  std::size_t free{0};        ///< Of them, free.
};

/// \brief One line saying how a map was projected: the z band \p used (from a detected floor, given, or the
/// whole height; none for a 2D map: \p used null), how unknown cells were treated and the inflation radius,
/// e.g. "z band [0.08, 1.04) m; unknown cells: obstacles; inflation 0 m".
std::string describeProjection(const OctoMapProjection& projection, const ZBandUsed* used);

/// \brief The floor of an occupancy tree, from its leaves (given as (z of the bottom, size, occupied)) in
/// voxel layers of \p resolution above \p minz: the lowest layer where occupied voxels cover at least half
/// of the layer's observed area and at least 5 % of \p footprint cells, extended upwards through the layers
/// just above it that qualify too (a thick or uneven floor, at most 0.3 m). Returns the floor's top in
/// metres, or NaN when no layer qualifies (a map without a floor, e.g. obstacle columns on free space).
struct LeafSlab {
  double zBottom;  ///< z of the leaf's bottom face, metres.
  double size;     ///< Edge of the leaf, metres.
  bool occupied;   ///< Occupied or free.
};
double detectFloorTop(const std::vector<LeafSlab>& leaves, double resolution, double minz, double maxz,
                      double footprint);

/// \brief Reads an OctoMap `.bt` (binary OcTree) or `.ot` (any tree; must be an OcTree) file and projects it.
///
/// The grid has the tree's resolution; its cells align with the tree's voxels. A cell is Occupied if any
/// occupied leaf whose z extent overlaps [zmin, zmax) covers it, Free if only free leaves do, Unknown
/// otherwise (then made Free when unknownAsFree), and finally inflated by inflateRadius.
/// Throws FileError / FormatError naming the file on any fault.
/// When \p used is given, it receives the band used and the observed and free cell counts.
OccupancyGrid readOctoMap(const std::string& file, const OctoMapProjection& projection = {},
                          ZBandUsed* used = nullptr);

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
