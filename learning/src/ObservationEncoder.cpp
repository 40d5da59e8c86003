#include "ompl_dqn/learning/ObservationEncoder.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_dqn::learning {

void EncoderConfig::validate() const {
  if (radius < 1 || radius > 32) throw std::invalid_argument("window radius must be in [1, 32]");
  if (!(distanceScale > 0.0)) throw std::invalid_argument("distance scale must be positive");
  if (coarseRadius < 0 || coarseRadius > 16) throw std::invalid_argument("coarse radius must be in [0, 16]");
  if (coarseBlock < 1 || coarseBlock > 64) throw std::invalid_argument("coarse block must be in [1, 64]");
}

int EncoderConfig::size() const {
  const int side = 2 * radius + 1;
  const int coarse = 2 * coarseRadius + 1;
  return side * side * (visitedChannel ? 2 : 1) + (coarseRadius > 0 ? coarse * coarse : 0) + 3;
}

ObservationEncoder::ObservationEncoder(const EncoderConfig& config) : config_(config) {
  config.validate();
  size_ = config.size();
}

void ObservationEncoder::encode(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                const std::vector<std::uint16_t>& visits, float* out) const {
  const int r = config_.radius, side = 2 * r + 1;
  float* occ = out;
  float* vis = out + side * side;
  const maps::CellState* cells = grid.cells().data();
  for (int dy = -r; dy <= r; ++dy) {
    const int y = agent.y + dy;
    for (int dx = -r; dx <= r; ++dx) {
      const int x = agent.x + dx;
      const int k = (dy + r) * side + (dx + r);
      if (grid.inBounds(x, y)) {
        const std::size_t i = grid.index(x, y);
        occ[k] = cells[i] == maps::CellState::Free ? 0.0f : 1.0f;
        if (config_.visitedChannel) vis[k] = visits[i] > 0 ? 1.0f : 0.0f;
      } else {
        occ[k] = 1.0f;
        if (config_.visitedChannel) vis[k] = 0.0f;
      }
    }
  }
  float* tail = out + side * side * (config_.visitedChannel ? 2 : 1);
  if (config_.coarseRadius > 0) {
    const int k = config_.coarseRadius, b = config_.coarseBlock, half = b / 2;
    for (int by = -k; by <= k; ++by)
      for (int bx = -k; bx <= k; ++bx) {
        int blocked = 0;
        const int x0 = agent.x + bx * b - half, y0 = agent.y + by * b - half;
        for (int y = y0; y < y0 + b; ++y)
          for (int x = x0; x < x0 + b; ++x) blocked += !grid.isFree(x, y);
        *tail++ = static_cast<float>(blocked) / static_cast<float>(b * b);
      }
  }
  const double gx = goal.x - agent.x, gy = goal.y - agent.y, d = std::hypot(gx, gy);
  tail[0] = d > 0 ? static_cast<float>(gx / d) : 0.0f;
  tail[1] = d > 0 ? static_cast<float>(gy / d) : 0.0f;
  tail[2] = static_cast<float>(std::min(1.0, d / config_.distanceScale));
}

}  // namespace ompl_dqn::learning
