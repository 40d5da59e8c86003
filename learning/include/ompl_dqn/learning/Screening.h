#pragma once
/// \file Screening.h
/// \brief The paper's similarity screening code (section 2.1, Figures 1 and 2).

#include <cstdint>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::learning {

/// \brief The screening matrix W of the paper's Figure 1; row 0 is the row y - 1, column 0 the column x - 1.
inline constexpr int kScreeningMatrix[3][3] = {{1, 2, 4}, {128, 0, 8}, {64, 32, 16}};

/// \brief code = sum(W o N) over the 3 x 3 neighbourhood N of \p cell (1 = obstacle; out of bounds and
/// unknown count as obstacles): a number 0..255 that identifies the local obstacle pattern. With a \p frame
/// (a symmetry of GridSymmetry.h, as the canonical frame encodes the state in), N is the neighbourhood seen
/// in that frame, so that the symmetric images of one pattern share a code.
std::uint8_t screeningCode(const maps::OccupancyGrid& grid, maps::Cell cell, int frame = 0);

}  // namespace ompl_dqn::learning
