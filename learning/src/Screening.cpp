#include "ompl_dqn/learning/Screening.h"

#include "ompl_dqn/learning/GridSymmetry.h"

namespace ompl_dqn::learning {

std::uint8_t screeningCode(const maps::OccupancyGrid& grid, maps::Cell cell, int frame) {
  int code = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      const Offset o = invertSymmetry(frame, c - 1, r - 1);
      if (!grid.isFree(cell.x + o.x, cell.y + o.y)) code += kScreeningMatrix[r][c];
    }
  return static_cast<std::uint8_t>(code);
}

}  // namespace ompl_dqn::learning
