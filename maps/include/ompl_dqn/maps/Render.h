#pragma once
/// \file Render.h
/// \brief PNG pictures of grids with paths drawn on them.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "ompl_dqn/maps/CellFrame.h"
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

/// \brief The units of a map picture's axes.
enum class MapAxes {
  /// \brief Metres when the map has a metric frame (a resolution other than 1 or an origin other than
  /// (0, 0): OctoMaps, ROS maps), cells otherwise (random worlds, MovingAI, OMPL grid text, images).
  Automatic,
  /// \brief Metres in the map's frame below and left (x east, y north), cell indices above and right.
  Metres,
  /// \brief Cell indices below and left: x the column, y the row in the file's numbering
  /// (RenderOptions::cells), as `--start`/`--goal` take them; each label sits at its cell's centre.
  Cells,
};

/// \brief What to draw.
struct RenderOptions {
  /// \brief Pixels per cell; 0 chooses one so that the longer side is about 1200 pixels (at most 40 a cell).
  int cellPixels{0};
  /// \brief Paths drawn in order. Paths that overlap stay visible: each is shifted sideways by its own
  /// offset and drawn narrower than the ones before it (MapFigureLayout::paths).
  std::vector<PathOverlay> paths;
  /// \brief Start cell, drawn blue (as in the paper's figures).
  std::optional<Cell> start;
  /// \brief Goal cell, drawn green.
  std::optional<Cell> goal;
  /// \brief Title above the map (empty: none).
  std::string title;
  /// \brief Draw grid lines between cells (only when cells are at least 8 pixels).
  bool gridLines{true};
  /// \brief Units of the axes.
  MapAxes axes{MapAxes::Automatic};
  /// \brief How the map's file numbers its cells (LoadedMap::cells): the cell axes and the legend's start and
  /// goal cells follow it, so that they read as --start/--goal take them (MovingAI, images: rows from the top).
  CellConvention cells{CellConvention::GridRows};
};

/// \brief A rectangle of a picture in pixels: x to the right and y down from its top-left corner.
struct PixelRect {
  double x{0.0};       ///< Left edge.
  double y{0.0};       ///< Top edge.
  double width{0.0};   ///< Width.
  double height{0.0};  ///< Height.
  /// \brief x + width.
  double right() const { return x + width; }
  /// \brief y + height.
  double bottom() const { return y + height; }
  /// \brief True when the two share an area of positive size (rectangles that only touch do not).
  bool intersects(const PixelRect& o) const;
  /// \brief True when \p o lies inside this rectangle, edges included.
  bool contains(const PixelRect& o) const;
  /// \brief The smallest rectangle holding both (an empty rectangle, width and height 0, holds nothing).
  PixelRect united(const PixelRect& o) const;
};

/// \brief One tick of an axis of a map picture.
struct AxisTick {
  double value{0.0};  ///< Metres, or a cell index.
  double pixel{0.0};  ///< Where it is drawn: x on a horizontal axis, y on a vertical one, page pixels.
  std::string label;  ///< Its label.
};

/// \brief One text of a picture: where it is drawn and the box it covers (cairo's extents).
struct FigureText {
  std::string text;   ///< The text.
  double x{0.0};      ///< Start of its baseline.
  double y{0.0};      ///< Start of its baseline.
  double size{12.0};  ///< Font size, pixels (sans-serif).
  bool bold{false};   ///< Bold face.
  double angle{0.0};  ///< Rotation about (x, y), radians anticlockwise (pi / 2: reads upwards).
  PixelRect box;  ///< The box it covers on the page: its glyphs' outlines and its logical extents (advance
                  ///< by the font's ascent and descent), rotated, as cairo's path extents give them.
  /// \brief Moves the text so that its box's top-left corner is at (\p left, \p top).
  FigureText& moveBoxTo(double left, double top);
};

/// \brief \p v as an axis label with as many decimals as a tick \p step needs (2.5 for step 0.5, 3 for step 1;
/// never "-0"): the map pictures' metre ticks and scale bar, the charts' length ticks.
std::string tickLabel(double v, double step);

/// \brief \p text with its baseline starting at (0, 0), measured with cairo as renderPng() and the tool's
/// charts draw it.
FigureText measureText(const std::string& text, double size, bool bold = false, double angle = 0.0);

/// \brief How one path is drawn.
struct PathStyle {
  double width{0.0};   ///< Line width, pixels.
  double offset{0.0};  ///< Sideways shift, pixels, to the left of the direction of travel (negative: right).
};

/// \brief One entry of a map picture's legend.
struct LegendEntry {
  /// \brief What the entry shows.
  enum class Kind { Path, Start, Goal, Free, Occupied, Unknown, ScaleBar };
  Kind kind{Kind::Path};  ///< What the entry shows.
  std::size_t path{0};    ///< Kind::Path: the index into RenderOptions::paths.
  PixelRect sample;       ///< Where its sample (line, marker, swatch or bar) is drawn.
};

/// \brief Where renderPng() draws everything, computed from the grid, the options and cairo's text extents.
/// The legend and every label lie outside the map, inside the page.
struct MapFigureLayout {
  int cellPixels{0};                 ///< Pixels per cell.
  bool metres{false};                ///< The axes below and left are in metres (else in cells).
  PixelRect page;                    ///< The whole picture; x = y = 0.
  PixelRect map;                     ///< The cells: cell (x, y) is the square at map.x + x * cellPixels,
                                     ///< map.bottom() - (y + 1) * cellPixels.
  PixelRect legend;                  ///< The legend: beside the map (right) or below it.
  bool legendBeside{false};          ///< The legend is right of the map (else below it).
  std::vector<AxisTick> bottom;      ///< Ticks below the map: x in metres or cells.
  std::vector<AxisTick> left;        ///< Ticks left of the map: y in metres or cells.
  std::vector<AxisTick> top;         ///< Ticks above the map: the cell column, when metres is set.
  std::vector<AxisTick> right;       ///< Ticks right of the map: the cell row, when metres is set.
  double scaleBarMetres{0.0};        ///< Length of the legend's scale bar, metres (0: none, cell axes).
  std::vector<PathStyle> paths;      ///< One per RenderOptions::paths.
  std::vector<LegendEntry> entries;  ///< The legend, in order.
  std::vector<FigureText> texts;     ///< Every text: title, tick labels, axis titles, legend texts.
};

/// \brief The layout renderPng() draws. Throws InvalidArgument on an empty grid or a map of more than 100
/// megapixels.
MapFigureLayout layoutMapFigure(const OccupancyGrid& grid, const RenderOptions& options = {});

/// \brief Writes a PNG of \p grid, north up: free white, occupied black, unknown grey, with axes, tick
/// labels, a legend (and for metric maps a scale bar) outside the map (layoutMapFigure()). Written
/// atomically.
void renderPng(const OccupancyGrid& grid, const std::string& file, const RenderOptions& options = {});

}  // namespace ompl_dqn::maps
