#include "ompl_dqn/maps/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridLimits.h"

namespace ompl_dqn::maps {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, WorldPoint origin, CellState fill)
    : width_(width), height_(height), resolution_(resolution), origin_(origin) {
  if (width <= 0 || height <= 0)
    throw InvalidArgument("OccupancyGrid: size must be positive, got " + std::to_string(width) + " x " +
                          std::to_string(height));
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InvalidArgument("OccupancyGrid: resolution must be positive, got " + std::to_string(resolution));
  if (!std::isfinite(origin.x) || !std::isfinite(origin.y))
    throw InvalidArgument("OccupancyGrid: origin must be finite");
  cells_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), fill);
}

static std::string describe(int x, int y, int w, int h) {
  return "cell (" + std::to_string(x) + ", " + std::to_string(y) + ") is outside the " + std::to_string(w) +
         " x " + std::to_string(h) + " grid";
}

CellState OccupancyGrid::at(int x, int y) const {
  if (!inBounds(x, y)) throw std::out_of_range(describe(x, y, width_, height_));
  return cells_[index(x, y)];
}

void OccupancyGrid::set(int x, int y, CellState state) {
  if (!inBounds(x, y)) throw std::out_of_range(describe(x, y, width_, height_));
  cells_[index(x, y)] = state;
}

std::size_t OccupancyGrid::count(CellState state) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), state));
}

WorldPoint OccupancyGrid::worldToGrid(WorldPoint p) const {
  return {(p.x - origin_.x) / resolution_, (p.y - origin_.y) / resolution_};
}

Cell OccupancyGrid::worldToCell(WorldPoint p) const {
  const WorldPoint g = worldToGrid(p);
  // Clamp before the cast so that far-away points stay out of bounds instead of overflowing.
  const double lim = 1e9;
  return {static_cast<int>(std::floor(std::clamp(g.x, -lim, lim))),
          static_cast<int>(std::floor(std::clamp(g.y, -lim, lim)))};
}

WorldPoint OccupancyGrid::cellCenter(Cell c) const {
  return {origin_.x + (c.x + 0.5) * resolution_, origin_.y + (c.y + 0.5) * resolution_};
}

WorldPoint OccupancyGrid::upperCorner() const {
  return {origin_.x + width_ * resolution_, origin_.y + height_ * resolution_};
}

bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
  return a.width_ == b.width_ && a.height_ == b.height_ && a.resolution_ == b.resolution_ &&
         a.origin_.x == b.origin_.x && a.origin_.y == b.origin_.y && a.cells_ == b.cells_;
}

namespace {

// Felzenszwalb and Huttenlocher's exact 1D squared distance transform, in place: f[i] becomes
// min_j (f[j] + (i - j)^2). v and z are scratch of n and n + 1 entries.
void squaredDistance1D(std::vector<double>& f, std::size_t n, std::vector<std::size_t>& v,
                       std::vector<double>& z, std::vector<double>& out) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::size_t k = 0, first = 0;
  while (first < n && f[first] == kInf) ++first;
  if (first == n) return;  // no source on this line: every entry stays infinite
  v[0] = first;
  z[0] = -kInf;
  z[1] = kInf;
  for (std::size_t q = first + 1; q < n; ++q) {
    if (f[q] == kInf) continue;
    const auto dq = static_cast<double>(q);
    const auto intersection = [&] {
      const auto dv = static_cast<double>(v[k]);
      return ((f[q] + dq * dq) - (f[v[k]] + dv * dv)) / (2.0 * (dq - dv));
    };
    double s = intersection();
    while (s <= z[k]) {  // z[0] = -inf ends this
      --k;
      s = intersection();
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (std::size_t q = 0; q < n; ++q) {
    while (z[k + 1] < static_cast<double>(q)) ++k;
    const double d = static_cast<double>(q) - static_cast<double>(v[k]);
    out[q] = d * d + f[v[k]];
  }
  std::copy(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(n), f.begin());
}

}  // namespace

void inflate(OccupancyGrid& grid, double radius) {
  if (!(radius > 0.0)) return;
  const double r = radius / grid.resolution();  // in cells
  const double r2 = r * r + 1e-9;
  if (r2 < 1.0) return;  // no neighbour's centre is within reach
  // Squared distance, in cells, from every cell centre to the nearest Occupied centre: an exact Euclidean
  // distance transform (rows, then columns), linear in the cells whatever the radius.
  const auto w = static_cast<std::size_t>(grid.width()), h = static_cast<std::size_t>(grid.height());
  std::vector<double> d(w * h);
  for (std::size_t i = 0; i < d.size(); ++i)
    d[i] = grid.cells()[i] == CellState::Occupied ? 0.0 : std::numeric_limits<double>::infinity();
  const std::size_t n = std::max(w, h);
  std::vector<double> line(n), z(n + 1), out(n);
  std::vector<std::size_t> v(n);
  for (std::size_t y = 0; y < h; ++y) {
    std::copy(d.begin() + static_cast<std::ptrdiff_t>(y * w),
              d.begin() + static_cast<std::ptrdiff_t>((y + 1) * w), line.begin());
    squaredDistance1D(line, w, v, z, out);
    std::copy(line.begin(), line.begin() + static_cast<std::ptrdiff_t>(w),
              d.begin() + static_cast<std::ptrdiff_t>(y * w));
  }
  for (std::size_t x = 0; x < w; ++x) {
    for (std::size_t y = 0; y < h; ++y) line[y] = d[y * w + x];
    squaredDistance1D(line, h, v, z, out);
    for (std::size_t y = 0; y < h; ++y) d[y * w + x] = line[y];
  }
  for (std::size_t i = 0; i < d.size(); ++i)
    if (d[i] <= r2) grid.set(grid.cellOf(i), CellState::Occupied);
}

namespace {

// Decimal digits that survive the round trip through a double (std::numeric_limits<double>::digits10): more
// would print the binary value's noise (1000.0950000000001) rather than the number it stands for.
constexpr int kSignificantDigits = std::numeric_limits<double>::digits10;

// Digits before the decimal point of |v|; 0 below 1.
int wholeDigits(double v) {
  const double a = std::abs(v);
  return a >= 1.0 ? static_cast<int>(std::floor(std::log10(a))) + 1 : 0;
}

// Finite \p v in fixed notation with at most \p decimals decimals and kSignificantDigits significant digits,
// trailing zeros (and a trailing point) dropped.
std::string fixedTrimmed(double v, int decimals) {
  const int p = std::clamp(std::min(decimals, kSignificantDigits - wholeDigits(v)), 0, kSignificantDigits);
  char buf[400];  // DBL_MAX has 309 digits before the point
  std::snprintf(buf, sizeof buf, "%.*f", p, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
  }
  return s == "-0" ? "0" : s;
}

// The decimals \p v needs, written with kSignificantDigits significant digits.
int decimalsOf(double v) {
  const std::string s = fixedTrimmed(v, kSignificantDigits);
  const auto dot = s.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(s.size() - dot - 1);
}

}  // namespace

std::string metreText(const OccupancyGrid& grid, double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  const int decimals = std::max(
      {decimalsOf(grid.origin().x), decimalsOf(grid.origin().y), decimalsOf(grid.resolution() / 2.0)});
  return fixedTrimmed(v, decimals);
}

std::string metreText(const OccupancyGrid& grid, WorldPoint p) {
  return "(" + metreText(grid, p.x) + ", " + metreText(grid, p.y) + ") m";
}

void replaceUnknown(OccupancyGrid& grid, CellState state) {
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.at(x, y) == CellState::Unknown) grid.set(x, y, state);
}

OccupancyGrid refineGrid(const OccupancyGrid& grid, int k) {
  if (k < 1 || k > kMaxRefine)
    throw InvalidArgument("refineGrid: k must be in [1, " + std::to_string(kMaxRefine) + "], got " +
                          std::to_string(k));
  if (static_cast<double>(grid.width()) * k * grid.height() * k > static_cast<double>(maxGridCells()))
    throw InvalidArgument("refineGrid: " + std::to_string(grid.width()) + " x " +
                          std::to_string(grid.height()) + " cells at " + std::to_string(k) + " x " +
                          std::to_string(k) + " a cell are more than the " + std::to_string(maxGridCells()) +
                          " cells allowed");
  OccupancyGrid out(grid.width() * k, grid.height() * k, grid.resolution() / k, grid.origin());
  for (int y = 0; y < out.height(); ++y)
    for (int x = 0; x < out.width(); ++x) out.set(x, y, grid.at(x / k, y / k));
  return out;
}

}  // namespace ompl_dqn::maps
