#include "ompl_dqn/learning/ExactCost.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

void moveCosts(const maps::OccupancyGrid& grid, const std::vector<double>& costToGo, maps::Cell cell,
               double costs[kActions]) {
  for (int a = 0; a < kActions; ++a) {
    const int dx = maps::kMoveDx[a], dy = maps::kMoveDy[a];
    costs[a] = std::numeric_limits<double>::infinity();
    if (!grid.isFree(cell) || !maps::moveAllowed(grid, cell, dx, dy)) continue;
    const double step = (dx != 0 && dy != 0) ? maps::kSqrt2 : 1.0;
    costs[a] = step + costToGo[grid.index(cell.x + dx, cell.y + dy)];
  }
}

std::uint8_t optimalMoves(const maps::OccupancyGrid& grid, const std::vector<double>& costToGo,
                          maps::Cell cell, double tolerance) {
  if (!grid.isFree(cell)) return 0;
  const double best = costToGo[grid.index(cell.x, cell.y)];
  if (!std::isfinite(best) || best == 0.0) return 0;
  double costs[kActions];
  moveCosts(grid, costToGo, cell, costs);
  std::uint8_t set = 0;
  for (int a = 0; a < kActions; ++a)
    if (costs[a] <= best + tolerance) set |= static_cast<std::uint8_t>(1u << a);
  return set;
}

void OptimalMoveLabels::reset(const maps::OccupancyGrid& grid, maps::Cell goal) {
  grid_ = &grid;
  search_.costToGo(grid, goal, costToGo_);
}

MoveLabel OptimalMoveLabels::at(maps::Cell cell, int frame) const {
  MoveLabel label;
  label.optimal = applySymmetryToActions(frame, optimalMoves(*grid_, costToGo_, cell));
  double costs[kActions];
  moveCosts(*grid_, costToGo_, cell, costs);
  const double best = grid_->isFree(cell) ? costToGo_[grid_->index(cell.x, cell.y)] : 0.0;
  for (int a = 0; a < kActions; ++a) {
    const double regret = std::isfinite(best) ? costs[worldAction(frame, a)] - best : kRegretCap;
    label.regret[a] = static_cast<float>(best == 0.0 ? 0.0 : std::clamp(regret, 0.0, kRegretCap));
  }
  return label;
}

MoveLabel OptimalMoveLabels::at(maps::Cell cell, int frame, const std::vector<std::uint16_t>& visits,
                                double penalty) const {
  MoveLabel label = at(cell, frame);
  if (penalty == 0.0 || label.optimal == 0) return label;
  double raised[kActions], best = kRegretCap;
  for (int a = 0; a < kActions; ++a) {
    const int w = worldAction(frame, a);
    const int x = cell.x + maps::kMoveDx[w], y = cell.y + maps::kMoveDy[w];
    const bool inside = x >= 0 && y >= 0 && x < grid_->width() && y < grid_->height();
    raised[a] = label.regret[a] + (inside ? penalty * visits[grid_->index(x, y)] : 0.0);
    best = std::min(best, raised[a]);
  }
  label.optimal = 0;
  for (int a = 0; a < kActions; ++a) {
    label.regret[a] = static_cast<float>(std::min(raised[a] - best, kRegretCap));
    if (raised[a] <= best + 1e-9) label.optimal = static_cast<std::uint8_t>(label.optimal | (1u << a));
  }
  return label;
}

}  // namespace ompl_dqn::learning
