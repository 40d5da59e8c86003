#pragma once
/// \file GridLimits.h
/// \brief The one size limit every map reader checks before it allocates a grid, and the physical range of
/// resolutions and origins that readers accept.
///
/// The cell limit is a process-wide setting (the tool's `--max-cells`): readers are reached from deep inside
/// training and benchmarking, where threading a parameter through every caller would spread one option over
/// the whole code base. The default, 2^24 cells (4096 x 4096), is 16 times a 1024 x 1024 world and 180 times
/// OctoMap's geb079 scan; a reader needs at most about 8 bytes a cell at its peak, so any file within the
/// default limit reads in about 130 MB.

#include <cstddef>
#include <string>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief Default of maxGridCells(): 2^24 = 16,777,216 cells.
inline constexpr std::size_t kDefaultMaxGridCells = std::size_t{1} << 24;
/// \brief The highest value setMaxGridCells() accepts: 2^31 cells (a grid side stays an int).
inline constexpr std::size_t kMaxGridCellsCeiling = std::size_t{1} << 31;

/// \brief Resolutions readers accept, metres a cell: [kMinResolution, kMaxResolution].
inline constexpr double kMinResolution = 1e-4;
/// \brief See kMinResolution.
inline constexpr double kMaxResolution = 1e3;
/// \brief Readers accept origins (and map extents) with |x|, |y| <= kMaxCoordinate metres.
inline constexpr double kMaxCoordinate = 1e7;

/// \brief The largest grid, in cells, a reader allocates.
std::size_t maxGridCells();
/// \brief Sets maxGridCells(); throws InvalidArgument outside [1, kMaxGridCellsCeiling].
void setMaxGridCells(std::size_t cells);

/// \brief Throws FormatError naming \p file when a \p width x \p height grid exceeds maxGridCells()
/// (or a side is not positive). \p bytesPerCell is the reader's peak memory a cell, reported in the message.
void checkGridSize(const std::string& file, double width, double height, std::size_t bytesPerCell = 1);

/// \brief Throws FormatError naming \p file when \p resolution is outside [kMinResolution, kMaxResolution]
/// or a coordinate of \p origin or of the grid's far corner is beyond kMaxCoordinate.
void checkPhysicalRange(const std::string& file, double resolution, WorldPoint origin, double width = 0,
                        double height = 0);

}  // namespace ompl_dqn::maps
