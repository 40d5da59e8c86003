#pragma once
/// \file OccupancyGrid.h
/// \brief A 2D occupancy grid with the project's one set of conventions (see DESIGN.md).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ompl_dqn::maps {

/// \brief The state of one cell.
enum class CellState : std::uint8_t {
  Free = 0,      ///< Observed free.
  Occupied = 1,  ///< Observed occupied (an obstacle).
  Unknown = 2,   ///< Never observed. Treated as an obstacle by every planner.
};

/// \brief Integer cell coordinates: \c x is the column, \c y the row.
struct Cell {
  int x{0};  ///< Column, 0 <= x < width.
  int y{0};  ///< Row, 0 <= y < height.
  friend bool operator==(const Cell& a, const Cell& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Cell& a, const Cell& b) { return !(a == b); }
};

/// \brief A point in world coordinates (metres).
struct WorldPoint {
  double x{0.0};  ///< World x.
  double y{0.0};  ///< World y.
};

/// \brief A width x height grid of cells of side \c resolution metres whose cell (0, 0) has its
/// lower corner at \c origin.
///
/// Cell (x, y) covers the world square origin + [x, x+1) * resolution by origin + [y, y+1) * resolution.
/// World y grows with y; figures draw y upwards (north up). Out of bounds counts as an obstacle;
/// so do unknown cells (see isFree()).
class OccupancyGrid {
 public:
  /// \brief An empty 0 x 0 grid.
  OccupancyGrid() = default;
  /// \brief A width x height grid filled with \p fill. Throws InvalidArgument on non-positive sizes or
  /// resolution.
  OccupancyGrid(int width, int height, double resolution = 1.0, WorldPoint origin = {},
                CellState fill = CellState::Free);

  /// \brief Number of columns.
  int width() const { return width_; }
  /// \brief Number of rows.
  int height() const { return height_; }
  /// \brief Side of a cell in metres.
  double resolution() const { return resolution_; }
  /// \brief World coordinates of the lower corner of cell (0, 0).
  WorldPoint origin() const { return origin_; }
  /// \brief width * height.
  std::size_t size() const { return cells_.size(); }

  /// \brief True when 0 <= x < width and 0 <= y < height.
  bool inBounds(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }
  /// \brief inBounds(c.x, c.y).
  bool inBounds(Cell c) const { return inBounds(c.x, c.y); }
  /// \brief Row-major index y * width + x of an in-bounds cell (unchecked).
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  /// \brief The cell of row-major index \p i (unchecked).
  Cell cellOf(std::size_t i) const { return {static_cast<int>(i % width_), static_cast<int>(i / width_)}; }

  /// \brief The state of cell (x, y); throws std::out_of_range when it is out of bounds.
  CellState at(int x, int y) const;
  /// \brief at(c.x, c.y).
  CellState at(Cell c) const { return at(c.x, c.y); }
  /// \brief Sets cell (x, y); throws std::out_of_range when it is out of bounds.
  void set(int x, int y, CellState state);
  /// \brief set(c.x, c.y, state).
  void set(Cell c, CellState state) { set(c.x, c.y, state); }
  /// \brief True when (x, y) is in bounds and Free. Out of bounds and Unknown are not free.
  bool isFree(int x, int y) const { return inBounds(x, y) && cells_[index(x, y)] == CellState::Free; }
  /// \brief isFree(c.x, c.y).
  bool isFree(Cell c) const { return isFree(c.x, c.y); }
  /// \brief Number of cells in \p state.
  std::size_t count(CellState state) const;
  /// \brief Every cell, row-major.
  const std::vector<CellState>& cells() const { return cells_; }

  /// \brief The cell containing world point \p p (floor), whether or not it is in bounds.
  Cell worldToCell(WorldPoint p) const;
  /// \brief \p p in continuous cell units: cell (x, y) spans [x, x+1) x [y, y+1).
  WorldPoint worldToGrid(WorldPoint p) const;
  /// \brief The world coordinates of the centre of cell \p c.
  WorldPoint cellCenter(Cell c) const;
  /// \brief World coordinates of the upper corner of the grid: origin + (width, height) * resolution.
  WorldPoint upperCorner() const;

  /// \brief Same size, resolution, origin and cells.
  friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b);
  /// \brief Not equal.
  friend bool operator!=(const OccupancyGrid& a, const OccupancyGrid& b) { return !(a == b); }

 private:
  int width_{0};
  int height_{0};
  double resolution_{1.0};
  WorldPoint origin_{};
  std::vector<CellState> cells_;
};

/// \brief Marks every cell whose centre lies within \p radius metres of the centre of an Occupied cell
/// as Occupied (a disk-shaped robot of that radius). radius <= 0 leaves the grid unchanged.
void inflate(OccupancyGrid& grid, double radius);

/// \brief \p v, metres in \p grid's frame (a coordinate, an extent, a z bound of its projection), as text
/// that names it exactly: fixed notation with as many decimals as the grid's origin and half its resolution
/// need, so that every cell corner and centre is written exactly; trailing zeros dropped, at most 15
/// significant digits. At resolution 0.01 and origin (1000, 2000) a centre reads 1000.095, not 1000.1; far
/// from the origin (UTM) 523456.805, not 523457. Infinities read inf and -inf.
std::string metreText(const OccupancyGrid& grid, double v);

/// \brief "(x, y) m", each coordinate as metreText() writes it.
std::string metreText(const OccupancyGrid& grid, WorldPoint p);

/// \brief Turns every Unknown cell into \p state.
void replaceUnknown(OccupancyGrid& grid, CellState state);

/// \brief The most cells a cell that refineGrid() splits into, each way.
inline constexpr int kMaxRefine = 8;

/// \brief \p grid at \p k x \p k cells a cell: resolution / k, the same origin and world extent, each cell's
/// state in its k x k block. The same map at a finer resolution, as a user's 0.05 m map is a 0.1 m map at k =
/// 2. Throws InvalidArgument unless k is in [1, kMaxRefine].
OccupancyGrid refineGrid(const OccupancyGrid& grid, int k);

/// \brief The cell of refineGrid(grid, k) at the centre of \p c's block.
inline Cell refineCell(Cell c, int k) { return {c.x * k + k / 2, c.y * k + k / 2}; }

}  // namespace ompl_dqn::maps
