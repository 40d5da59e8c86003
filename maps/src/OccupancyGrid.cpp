#include "ompl_dqn/maps/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "ompl_dqn/maps/Errors.h"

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

void inflate(OccupancyGrid& grid, double radius) {
  if (!(radius > 0.0)) return;
  const double r = radius / grid.resolution();  // in cells
  const int reach = static_cast<int>(std::floor(r));
  std::vector<Cell> disk;
  for (int dy = -reach; dy <= reach; ++dy)
    for (int dx = -reach; dx <= reach; ++dx)
      if ((dx != 0 || dy != 0) && dx * dx + dy * dy <= r * r + 1e-9) disk.push_back({dx, dy});
  if (disk.empty()) return;
  const OccupancyGrid source = grid;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      if (source.cells()[source.index(x, y)] != CellState::Occupied) continue;
      for (const Cell& d : disk)
        if (grid.inBounds(x + d.x, y + d.y)) grid.set(x + d.x, y + d.y, CellState::Occupied);
    }
}

void replaceUnknown(OccupancyGrid& grid, CellState state) {
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      if (grid.at(x, y) == CellState::Unknown) grid.set(x, y, state);
}

}  // namespace ompl_dqn::maps
