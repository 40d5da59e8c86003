#include "ompl_dqn/learning/ObservationEncoder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/WindowSearch.h"

namespace ompl_dqn::learning {

void EncoderConfig::validate() const {
  if (radius < 1 || radius > 32) throw std::invalid_argument("window radius must be in [1, 32]");
  if (visitCap < 1 || visitCap > kMaxVisitCap)
    throw std::invalid_argument("visit cap must be in [1, " + std::to_string(kMaxVisitCap) + "]");
  if (!(distanceScale > 0.0)) throw std::invalid_argument("distance scale must be positive");
  if (coarseRadius < 0 || coarseRadius > 16) throw std::invalid_argument("coarse radius must be in [0, 16]");
  if (coarseBlock < 1 || coarseBlock > 64) throw std::invalid_argument("coarse block must be in [1, 64]");
  if (coarseVisited && coarseRadius == 0)
    throw std::invalid_argument("--coarse-visited needs the coarse view (--coarse-radius > 0)");
  if (priorRadius < 0 || priorRadius > radius)
    throw std::invalid_argument("prior radius must be in [0, the window radius " + std::to_string(radius) +
                                "] (0: the window radius)");
  if (priorRadius > 0 && !windowPrior)
    throw std::invalid_argument("--prior-radius needs the window prior (--window-prior on)");
  if (canonicalFrame && coarseRadius > 0 && coarseBlock % 2 == 0)
    throw std::invalid_argument(
        "the canonical frame needs an odd coarse block (even blocks are not centred)");
}

namespace {
// The coarse view's channels: the blocked fraction, then with coarseVisited the mean visited-channel value.
int coarseChannels(const EncoderConfig& c) { return c.coarseRadius == 0 ? 0 : (c.coarseVisited ? 2 : 1); }

}  // namespace

int EncoderConfig::size() const {
  const int side = 2 * radius + 1;
  const int coarse = 2 * coarseRadius + 1;
  return side * side * (visitedChannel ? 2 : 1) + coarse * coarse * coarseChannels(*this) + 3 +
         (windowPrior ? kActions : 0);
}

ObservationEncoder::ObservationEncoder(const EncoderConfig& config) : config_(config) {
  config.validate();
  size_ = config.size();
}

namespace {

// The views' values at world cell (x, y): out of bounds is an obstacle and not visited.
float occupied(const maps::OccupancyGrid& grid, int x, int y) { return grid.isFree(x, y) ? 0.0f : 1.0f; }

// The visited channel's value of a cell entered n times: min(n, cap) / cap.
float visitValue(std::uint16_t n, int cap) {
  return static_cast<float>(std::min<int>(n, cap)) / static_cast<float>(cap);
}

float visited(const maps::OccupancyGrid& grid, const std::vector<std::uint16_t>& visits, int x, int y,
              int cap) {
  return grid.inBounds(x, y) ? visitValue(visits[grid.index(x, y)], cap) : 0.0f;
}

// Coarse channel \p channel of the block at block offset o from the agent's block (out of bounds: blocked,
// not visited). The cells' values are summed as integers, so that a block's value does not depend on the
// order its cells are read in (the canonical frame's tie-break compares values across symmetries).
float coarseValue(const maps::OccupancyGrid& grid, const std::vector<std::uint16_t>& visits, maps::Cell agent,
                  Offset o, const EncoderConfig& c, int channel) {
  const int b = c.coarseBlock, x0 = agent.x + o.x * b - b / 2, y0 = agent.y + o.y * b - b / 2;
  int sum = 0;  // at most 64^2 cells of at most kMaxVisitCap
  for (int y = y0; y < y0 + b; ++y)
    for (int x = x0; x < x0 + b; ++x)
      sum += channel == 0 ? !grid.isFree(x, y)
                          : (grid.inBounds(x, y) ? std::min<int>(visits[grid.index(x, y)], c.visitCap) : 0);
  return static_cast<float>(sum) / static_cast<float>((channel == 0 ? 1 : c.visitCap) * b * b);
}

int compare(float a, float b) { return a < b ? -1 : (a > b ? 1 : 0); }

}  // namespace

void ObservationEncoder::writePrior(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                                    const std::vector<std::uint16_t>& visits, int frame, float* out) const {
  // One search per thread and radius: the encoder itself stays const and shareable.
  thread_local std::unique_ptr<WindowSearchScorer> search;
  thread_local int radius = 0;
  if (!search || radius != config_.priorSearchRadius()) {
    radius = config_.priorSearchRadius();
    search = std::make_unique<WindowSearchScorer>(radius, kPriorVisitedPenalty);
  }
  float world[kActions];
  (*search)(grid, agent, goal, visits, world);
  float best = -std::numeric_limits<float>::infinity();
  for (float v : world) best = std::max(best, v);
  for (int c = 0; c < kActions; ++c) {
    const float v = world[worldAction(frame, c)];
    out[c] = std::isfinite(v) ? std::max(v - best, -kPriorFloor) : -kPriorFloor;
  }
}

int ObservationEncoder::compareViews(const maps::OccupancyGrid& grid, maps::Cell agent,
                                     const std::vector<std::uint16_t>& visits, int s, int t) const {
  const int r = config_.radius;
  for (int v = -r; v <= r; ++v)
    for (int u = -r; u <= r; ++u) {
      const Offset a = invertSymmetry(s, u, v), b = invertSymmetry(t, u, v);
      if (const int c = compare(occupied(grid, agent.x + a.x, agent.y + a.y),
                                occupied(grid, agent.x + b.x, agent.y + b.y)))
        return c;
    }
  if (config_.visitedChannel)
    for (int v = -r; v <= r; ++v)
      for (int u = -r; u <= r; ++u) {
        const Offset a = invertSymmetry(s, u, v), b = invertSymmetry(t, u, v);
        if (const int c = compare(visited(grid, visits, agent.x + a.x, agent.y + a.y, config_.visitCap),
                                  visited(grid, visits, agent.x + b.x, agent.y + b.y, config_.visitCap)))
          return c;
      }
  const int k = config_.coarseRadius;
  for (int ch = 0; ch < coarseChannels(config_); ++ch)
    for (int by = -k; by <= k; ++by)
      for (int bx = -k; bx <= k; ++bx)
        if (const int c = compare(coarseValue(grid, visits, agent, invertSymmetry(s, bx, by), config_, ch),
                                  coarseValue(grid, visits, agent, invertSymmetry(t, bx, by), config_, ch)))
          return c;
  return 0;
}

int ObservationEncoder::frame(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                              const std::vector<std::uint16_t>& visits) const {
  if (!config_.canonicalFrame) return 0;
  const std::uint8_t candidates = canonicalSymmetries(goal.x - agent.x, goal.y - agent.y);
  int best = -1;
  for (int s = 0; s < kSymmetries; ++s) {
    if (!(candidates & (1u << s))) continue;
    if (best < 0 || compareViews(grid, agent, visits, s, best) < 0) best = s;
  }
  return best;
}

int ObservationEncoder::encode(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                               const std::vector<std::uint16_t>& visits, float* out) const {
  const int s = frame(grid, agent, goal, visits);
  const int r = config_.radius, side = 2 * r + 1, w = grid.width();
  float* occ = out;
  float* vis = out + side * side;
  // Canonical (u, v) is world agent + u U + v V: a window row is a straight, strided run of world cells.
  const Offset U = invertSymmetry(s, 1, 0), V = invertSymmetry(s, 0, 1);
  const std::ptrdiff_t stride = U.x + static_cast<std::ptrdiff_t>(U.y) * w;
  const maps::CellState* cells = grid.cells().data();
  // The visited channel's values by visit count, each visitValue()'s own quotient (a window's cells cost a
  // lookup, not a division each).
  const int cap = config_.visitCap;
  float visitValues[kMaxVisitCap + 1];
  for (int n = 0; n <= cap; ++n) visitValues[n] = visitValue(static_cast<std::uint16_t>(n), cap);
  const auto visitOf = [&](std::uint16_t n) { return visitValues[std::min<int>(n, cap)]; };
  for (int v = -r; v <= r; ++v) {
    const int x0 = agent.x - r * U.x + v * V.x, y0 = agent.y - r * U.y + v * V.y;
    const int k0 = (v + r) * side;
    if (grid.inBounds(x0, y0) && grid.inBounds(x0 + 2 * r * U.x, y0 + 2 * r * U.y)) {
      std::ptrdiff_t i = static_cast<std::ptrdiff_t>(grid.index(x0, y0));
      for (int k = k0; k < k0 + side; ++k, i += stride) {
        occ[k] = cells[i] == maps::CellState::Free ? 0.0f : 1.0f;
        if (config_.visitedChannel) vis[k] = visitOf(visits[static_cast<std::size_t>(i)]);
      }
      continue;
    }
    for (int u = 0; u < side; ++u) {
      const int x = x0 + u * U.x, y = y0 + u * U.y;
      occ[k0 + u] = occupied(grid, x, y);
      if (config_.visitedChannel)
        vis[k0 + u] = grid.inBounds(x, y) ? visitOf(visits[grid.index(x, y)]) : 0.0f;
    }
  }
  float* tail = out + side * side * (config_.visitedChannel ? 2 : 1);
  const int k = config_.coarseRadius;
  for (int ch = 0; ch < coarseChannels(config_); ++ch)
    for (int by = -k; by <= k; ++by)
      for (int bx = -k; bx <= k; ++bx)
        *tail++ = coarseValue(grid, visits, agent, invertSymmetry(s, bx, by), config_, ch);
  const Offset g = applySymmetry(s, goal.x - agent.x, goal.y - agent.y);
  const double gx = g.x, gy = g.y, d = std::hypot(gx, gy);
  tail[0] = d > 0 ? static_cast<float>(gx / d) : 0.0f;
  tail[1] = d > 0 ? static_cast<float>(gy / d) : 0.0f;
  tail[2] = static_cast<float>(std::min(1.0, d / config_.distanceScale));
  if (config_.windowPrior) writePrior(grid, agent, goal, visits, s, tail + 3);
  return s;
}

}  // namespace ompl_dqn::learning
