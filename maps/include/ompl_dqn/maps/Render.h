#pragma once
/// \file Render.h
/// \brief PNG pictures of grids with paths drawn on them.

#include <optional>
#include <string>
#include <vector>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief An RGB colour, components in [0, 1].
struct Colour {
  double r{0.0};  ///< Red.
  double g{0.0};  ///< Green.
  double b{0.0};  ///< Blue.
};

/// \brief A polyline in world coordinates to draw over the grid.
struct PathOverlay {
  std::vector<WorldPoint> points;  ///< Vertices, in world coordinates.
  Colour colour{0.85, 0.1, 0.1};   ///< Line colour.
  std::string label;               ///< Legend text (empty: no legend entry).
};

/// \brief What to draw.
struct RenderOptions {
  /// \brief Pixels per cell; 0 chooses one so that the longer side is about 1200 pixels (at most 40 a cell).
  int cellPixels{0};
  /// \brief Paths drawn in order.
  std::vector<PathOverlay> paths;
  /// \brief Start cell, drawn blue (as in the paper's figures).
  std::optional<Cell> start;
  /// \brief Goal cell, drawn green.
  std::optional<Cell> goal;
  /// \brief Title above the map (empty: none).
  std::string title;
  /// \brief Draw grid lines between cells (only when cells are at least 8 pixels).
  bool gridLines{true};
};

/// \brief Writes a PNG of \p grid, north up: free white, occupied black, unknown grey. Written atomically.
void renderPng(const OccupancyGrid& grid, const std::string& file, const RenderOptions& options = {});

}  // namespace ompl_dqn::maps
