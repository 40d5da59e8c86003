#pragma once
// Hand-drawn grids for tests: rows written top-down ('#' an obstacle), north up.

#include <string>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::test {

inline maps::OccupancyGrid gridFrom(const std::vector<std::string>& rowsTopDown) {
  const int h = static_cast<int>(rowsTopDown.size()), w = static_cast<int>(rowsTopDown[0].size());
  maps::OccupancyGrid g(w, h);
  for (int r = 0; r < h; ++r)
    for (int x = 0; x < w; ++x)
      if (rowsTopDown[r][x] == '#') g.set(x, h - 1 - r, maps::CellState::Occupied);
  return g;
}

}  // namespace ompl_dqn::test
