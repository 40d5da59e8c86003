#include "ompl_dqn/learning/GridMdp.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::learning {

void MdpConfig::validate() const {
  if (maxSteps < 0) throw std::invalid_argument("max_steps must be >= 0 (0: automatic)");
  if (!(gamma > 0.0 && gamma <= 1.0)) throw std::invalid_argument("gamma must be in (0, 1]");
  if (!(progressScale >= 0.0) || !std::isfinite(progressScale))
    throw std::invalid_argument("progress scale must be >= 0");
  if (!(stepCost >= 0.0 && stepCost <= 1.0)) throw std::invalid_argument("step cost must be in [0, 1]");
}

namespace {
double dist(maps::Cell a, maps::Cell b) { return std::hypot(double(a.x - b.x), double(a.y - b.y)); }
}  // namespace

GridMdp::GridMdp(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell goal, const MdpConfig& config)
    : grid_(&grid), start_(start), goal_(goal), agent_(start), config_(config) {
  config.validate();
  if (!grid.isFree(start)) throw std::invalid_argument("GridMdp: the start cell is not free");
  if (!grid.isFree(goal)) throw std::invalid_argument("GridMdp: the goal cell is not free");
  if (start == goal) throw std::invalid_argument("GridMdp: start and goal are the same cell");
  c_ = dist(start, goal);
  maxSteps_ = config.maxSteps > 0 ? config.maxSteps : 4 * (grid.width() + grid.height());
  visits_.assign(grid.size(), 0);
  visits_[grid.index(start.x, start.y)] = 1;
  if (config.progressTerm && config.geodesicPotential)
    goalDistance_ = maps::GridSearch().distancesFrom(grid, goal);
}

double GridMdp::shapedDistanceReward(maps::Cell cell) const {
  return std::max(-1.0, 1.0 - (dist(cell, start_) + dist(cell, goal_)) / c_);
}

double GridMdp::potential(maps::Cell cell) const {
  double b = dist(cell, goal_);
  if (!goalDistance_.empty() && grid_->inBounds(cell)) {
    const double g = goalDistance_[grid_->index(cell.x, cell.y)];
    if (std::isfinite(g)) b = g;
  }
  return -config_.progressScale * b / c_;
}

bool GridMdp::collides(int a) const {
  return !maps::moveAllowed(*grid_, agent_, maps::kMoveDx[a], maps::kMoveDy[a]);
}

StepResult GridMdp::step(int a) {
  if (done_) throw std::logic_error("GridMdp::step after the episode ended");
  if (a < 0 || a >= kActions) throw std::invalid_argument("GridMdp::step: action must be 0..7");
  StepResult r;
  ++steps_;
  const maps::Cell from = agent_;
  if (collides(a)) {
    r.reward = -1.0;
    r.terminal = r.collided = true;
  } else {
    agent_ = {from.x + maps::kMoveDx[a], from.y + maps::kMoveDy[a]};
    r.stepCost = config_.stepCost * (maps::kMoveDx[a] != 0 && maps::kMoveDy[a] != 0 ? std::sqrt(2.0) : 1.0);
    std::uint16_t& v = visits_[grid_->index(agent_.x, agent_.y)];
    if (v < 65535) ++v;
    if (agent_ == goal_) {
      r.reward = 1.0;
      r.terminal = r.reachedGoal = true;
    } else {
      r.reward = shapedDistanceReward(agent_);
    }
    r.reward -= r.stepCost;
  }
  if (config_.progressTerm) {
    // Phi is taken at the agent's actual cell after the move: 0 at the goal, and after a collision the cell
    // the agent stayed in. Over any episode the term sums to gamma^T Phi(s_T) - Phi(s_0) (Ng et al., 1999):
    // returns of episodes that reach the goal or are truncated shift by the same -Phi(s_0), so their ranking
    // is kept, and a collision costs gamma^T k b_T / c more than without the term, so collisions only get
    // worse.
    r.progress = config_.gamma * potential(agent_) - potential(from);
    r.reward += r.progress;
  }
  if (!r.terminal && steps_ >= maxSteps_) r.truncated = true;
  done_ = r.terminal || r.truncated;
  return r;
}

}  // namespace ompl_dqn::learning
