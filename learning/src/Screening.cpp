#include "ompl_dqn/learning/Screening.h"

namespace ompl_dqn::learning {

std::uint8_t screeningCode(const maps::OccupancyGrid& grid, maps::Cell cell) {
  int code = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (!grid.isFree(cell.x - 1 + c, cell.y - 1 + r)) code += kScreeningMatrix[r][c];
  return static_cast<std::uint8_t>(code);
}

}  // namespace ompl_dqn::learning
