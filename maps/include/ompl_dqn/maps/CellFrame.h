#pragma once
/// \file CellFrame.h
/// \brief How a map file numbers its cells, so that cells typed on a command line or printed are the file's
/// own.
///
/// The grid's rows run up the map's y axis (row 0 is the bottom, DESIGN.md). Files that store rows top to
/// bottom and whose users count them that way (MovingAI `.map` and `.scen`: x = column, y = row from the top;
/// images: pixel column and row) are read flipped; their cells are flipped back when typed or printed. OctoMap,
/// ROS map_server (its map frame is y-up) and OMPL's grid text number cells as the grid does.

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::maps {

/// \brief Which way a file counts its rows.
enum class CellConvention {
  GridRows,     ///< y up from the bottom row, as the grid (OctoMap, ROS map_server, OMPL grid text).
  RowsFromTop,  ///< y down from the top row (MovingAI, images).
};

/// \brief The cell numbering of one map file: converts its cells to the grid's and back.
struct CellFrame {
  CellConvention convention{CellConvention::GridRows};  ///< How the file counts rows.
  int height{0};                                          ///< Rows of the map.

  /// \brief A cell given in the file's numbering, as a grid cell (cells outside the map stay outside).
  Cell toGrid(const Cell& file) const;
  /// \brief A grid cell in the file's numbering.
  Cell toFile(const Cell& grid) const;
  /// \brief One phrase for help and output: "x = column, y = row from the top, as in the file".
  const char* describe() const;
};

}  // namespace ompl_dqn::maps
