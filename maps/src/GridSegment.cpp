#include "ompl_dqn/maps/GridSegment.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_dqn::maps {

namespace {

constexpr double kEps = kSegmentTolerance;

// Calls visit(x, y) for every cell whose closed square, grown by kEps, meets the segment p-q (cell units),
// column by column. Stops early and returns false as soon as visit returns false.
template <typename Visit>
bool forEachTouchedCell(WorldPoint p, WorldPoint q, Visit&& visit) {
  const double lox = std::min(p.x, q.x), hix = std::max(p.x, q.x);
  const int x0 = static_cast<int>(std::floor(lox - kEps)), x1 = static_cast<int>(std::floor(hix + kEps));
  const double dx = q.x - p.x, dy = q.y - p.y;
  for (int x = x0; x <= x1; ++x) {
    // The part of the segment whose x lies in this column, [x - eps, x + 1 + eps].
    double ylo, yhi;
    if (std::abs(dx) < 1e-15) {
      ylo = std::min(p.y, q.y);
      yhi = std::max(p.y, q.y);
    } else {
      const double ta = std::clamp((x - kEps - p.x) / dx, 0.0, 1.0);
      const double tb = std::clamp((x + 1 + kEps - p.x) / dx, 0.0, 1.0);
      const double ya = p.y + ta * dy, yb = p.y + tb * dy;
      ylo = std::min(ya, yb);
      yhi = std::max(ya, yb);
    }
    const int y0 = static_cast<int>(std::floor(ylo - kEps)), y1 = static_cast<int>(std::floor(yhi + kEps));
    for (int y = y0; y <= y1; ++y)
      if (!visit(x, y)) return false;
  }
  return true;
}

bool blocked(const OccupancyGrid& grid, int x, int y) { return !grid.isFree(x, y); }

// Parameter t at which the segment p-q first meets the closed square of cell (x, y) grown by kEps
// (Liang-Barsky clipping); infinity when it never does.
double entryParameter(WorldPoint p, WorldPoint q, int x, int y) {
  double t0 = 0.0, t1 = 1.0;
  const double d[2] = {q.x - p.x, q.y - p.y};
  const double s[2] = {p.x, p.y};
  const double lo[2] = {x - kEps, y - kEps}, hi[2] = {x + 1 + kEps, y + 1 + kEps};
  for (int k = 0; k < 2; ++k) {
    if (std::abs(d[k]) < 1e-15) {
      if (s[k] < lo[k] || s[k] > hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double ta = (lo[k] - s[k]) / d[k], tb = (hi[k] - s[k]) / d[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return std::numeric_limits<double>::infinity();
  }
  return t0;
}

// Points far outside the grid are clamped so that a wild state cannot make the sweep run for ever;
// anything clamped is out of bounds, hence blocked, anyway.
WorldPoint toCells(const OccupancyGrid& grid, WorldPoint w) {
  const WorldPoint g = grid.worldToGrid(w);
  const double m = 4.0 + std::max(grid.width(), grid.height());
  return {std::clamp(g.x, -m, grid.width() + m), std::clamp(g.y, -m, grid.height() + m)};
}

}  // namespace

bool segmentFree(const OccupancyGrid& grid, WorldPoint a, WorldPoint b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return false;
  return forEachTouchedCell(toCells(grid, a), toCells(grid, b),
                            [&](int x, int y) { return !blocked(grid, x, y); });
}

double freeFraction(const OccupancyGrid& grid, WorldPoint a, WorldPoint b) {
  if (!std::isfinite(a.x) || !std::isfinite(a.y) || !std::isfinite(b.x) || !std::isfinite(b.y)) return -1.0;
  const WorldPoint p = toCells(grid, a), q = toCells(grid, b);
  double first = std::numeric_limits<double>::infinity();
  forEachTouchedCell(p, q, [&](int x, int y) {
    if (blocked(grid, x, y)) first = std::min(first, entryParameter(p, q, x, y));
    return true;
  });
  if (first == std::numeric_limits<double>::infinity()) return 1.0;
  if (first <= 0.0) return -1.0;
  const double len = std::hypot(q.x - p.x, q.y - p.y);
  return std::max(0.0, first - 1e-6 / std::max(len, 1e-12));
}

}  // namespace ompl_dqn::maps
