#include "ompl_dqn/maps/CellFrame.h"

namespace ompl_dqn::maps {

Cell CellFrame::toGrid(const Cell& file) const {
  return convention == CellConvention::RowsFromTop ? Cell{file.x, height - 1 - file.y} : file;
}

// The flip is its own inverse.
Cell CellFrame::toFile(const Cell& grid) const { return toGrid(grid); }

const char* CellFrame::describe() const {
  return convention == CellConvention::RowsFromTop ? "x = column, y = row from the top, as in the file"
                                                   : "x = column, y = row up from the bottom";
}

}  // namespace ompl_dqn::maps
