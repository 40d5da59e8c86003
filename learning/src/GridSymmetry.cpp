#include "ompl_dqn/learning/GridSymmetry.h"

namespace ompl_dqn::learning {

maps::OccupancyGrid transformGrid(const maps::OccupancyGrid& grid, int s) {
  const int w = grid.width(), h = grid.height();
  maps::OccupancyGrid out((s & 4) ? h : w, (s & 4) ? w : h, grid.resolution(), grid.origin());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) out.set(transformCell(s, {x, y}, w, h), grid.at(x, y));
  return out;
}

}  // namespace ompl_dqn::learning
