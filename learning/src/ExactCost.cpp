#include "ompl_dqn/learning/ExactCost.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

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

void OptimalMoveLabels::setHorizon(int horizon) {
  if (horizon < 0 || horizon > 32) throw std::invalid_argument("label horizon must be in [0, 32]");
  nextHorizon_ = horizon;
}

void OptimalMoveLabels::reset(const maps::OccupancyGrid& grid, maps::Cell goal) {
  if (nextHorizon_ != horizon_) {
    horizon_ = nextHorizon_;
    window_.reset();
  }
  grid_ = &grid;
  goal_ = goal;
  if (horizon_ == 0) search_.costToGo(grid, goal, costToGo_);
  noVisits_.resize(grid.size(), 0);  // all zero: only ever resized
}

void OptimalMoveLabels::costs(maps::Cell cell, const std::vector<std::uint16_t>& visits, double penalty,
                              double moveCost[kActions], double& best) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (horizon_ == 0) {
    moveCosts(*grid_, costToGo_, cell, moveCost);
    best = grid_->isFree(cell) ? costToGo_[grid_->index(cell.x, cell.y)] : 0.0;
    return;
  }
  std::fill(moveCost, moveCost + kActions, kInf);
  best = 0.0;
  if (!grid_->isFree(cell) || cell == goal_) return;  // labelled all 0, as without a horizon
  best = kInf;
  // Without visits the penalty charges nothing: any window will do.
  if (!window_ || (windowPenalty_ != penalty && &visits != &noVisits_)) {
    window_ = std::make_unique<WindowSearchScorer>(horizon_, penalty);
    windowPenalty_ = penalty;
  }
  float scores[kActions];
  (*window_)(*grid_, cell, goal_, visits, scores);
  for (int a = 0; a < kActions; ++a) {
    moveCost[a] = std::isfinite(scores[a]) ? -static_cast<double>(scores[a]) : kInf;
    best = std::min(best, moveCost[a]);
  }
}

MoveLabel OptimalMoveLabels::at(maps::Cell cell, int frame) const {
  return label(cell, frame, noVisits_, 0.0);
}

MoveLabel OptimalMoveLabels::label(maps::Cell cell, int frame, const std::vector<std::uint16_t>& visits,
                                   double penalty) const {
  MoveLabel label;
  double moveCost[kActions], best = 0.0;
  costs(cell, visits, penalty, moveCost, best);
  // The window search's scores are floats: ties within their rounding (costs differ by at least about
  // 1e-3 cells below a few hundred cells, sums of steps of 1 and sqrt 2 being what they are).
  const double tolerance = horizon_ > 0 ? 1e-4 + 1e-6 * best : 1e-9;  // float rounding grows with the cost
  std::uint8_t optimal = 0;
  if (std::isfinite(best) && best > 0.0)
    for (int a = 0; a < kActions; ++a)
      if (moveCost[a] <= best + tolerance) optimal = static_cast<std::uint8_t>(optimal | (1u << a));
  label.optimal = applySymmetryToActions(frame, optimal);
  for (int a = 0; a < kActions; ++a) {
    const double regret = std::isfinite(best) ? moveCost[worldAction(frame, a)] - best : kRegretCap;
    label.regret[a] = static_cast<float>(best == 0.0 ? 0.0 : std::clamp(regret, 0.0, kRegretCap));
  }
  return label;
}

MoveLabel OptimalMoveLabels::at(maps::Cell cell, int frame, const std::vector<std::uint16_t>& visits,
                                double penalty) const {
  if (horizon_ > 0) return label(cell, frame, visits, penalty);  // charged inside the window's search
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
