#pragma once
/// \file GridSegment.h
/// \brief Exact segment checks on a grid: a segment is free iff every cell it touches is free.
///
/// Cells are closed squares here: a segment through the shared corner of two obstacle cells touches both,
/// so it cannot slip through a "pinch"; a move between cell centres is free exactly when the
/// no-corner-cutting rule allows it. Points within 1e-9 cells of a cell border count as touching the
/// cells on both sides, so rounding never opens a gap.

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief Tolerance, in cells, within which a point counts as touching a neighbouring cell.
inline constexpr double kSegmentTolerance = 1e-9;

/// \brief True when every cell touched by the segment from \p a to \p b (world coordinates) is in bounds
/// and free.
bool segmentFree(const OccupancyGrid& grid, WorldPoint a, WorldPoint b);

/// \brief The largest t in [0, 1] such that the segment from a to a + t (b - a) touches no blocked cell,
/// minus a margin of about 1e-6 cells; 1 when the whole segment is free, and a negative value when
/// \p a itself touches a blocked cell.
double freeFraction(const OccupancyGrid& grid, WorldPoint a, WorldPoint b);

}  // namespace ompl_dqn::maps
