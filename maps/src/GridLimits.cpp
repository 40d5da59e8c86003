#include "ompl_dqn/maps/GridLimits.h"

#include <atomic>
#include <cmath>
#include <sstream>

#include "ompl_dqn/maps/Errors.h"

namespace ompl_dqn::maps {

namespace {
std::atomic<std::size_t> gMaxCells{kDefaultMaxGridCells};

std::string number(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// A whole number of cells or megabytes, in full below 1e15.
std::string count(double v) {
  if (!(v < 1e15)) return number(v);
  std::ostringstream s;
  s.precision(0);
  s << std::fixed << v;
  return s.str();
}
}  // namespace

std::size_t maxGridCells() { return gMaxCells.load(); }

void setMaxGridCells(std::size_t cells) {
  if (cells < 1 || cells > kMaxGridCellsCeiling)
    throw InvalidArgument("the grid-size limit must be in [1, " + std::to_string(kMaxGridCellsCeiling) +
                          "] cells, got " + std::to_string(cells));
  gMaxCells.store(cells);
}

void checkGridSize(const std::string& file, double width, double height, std::size_t bytesPerCell) {
  if (!(width >= 1 && height >= 1)) throw FormatError(file, "the grid has an empty extent");
  const double cells = width * height;
  if (cells > static_cast<double>(maxGridCells()))
    throw FormatError(file, "the grid would be " + count(std::round(width)) + " x " +
                                count(std::round(height)) + " = " + count(std::round(cells)) +
                                " cells (about " +
                                count(std::ceil(cells * static_cast<double>(bytesPerCell) / 1e6)) +
                                " MB to read), more than the limit of " + std::to_string(maxGridCells()) +
                                " cells (raise it with --max-cells)");
}

void checkPhysicalRange(const std::string& file, double resolution, WorldPoint origin, double width,
                        double height) {
  if (!(resolution >= kMinResolution && resolution <= kMaxResolution))
    throw FormatError(file, "resolution " + number(resolution) + " m is outside [" + number(kMinResolution) +
                                ", " + number(kMaxResolution) + "] m");
  const double farX = origin.x + width * resolution, farY = origin.y + height * resolution;
  for (const double c : {origin.x, origin.y, farX, farY})
    if (!(std::abs(c) <= kMaxCoordinate))
      throw FormatError(file, "the map reaches coordinate " + number(c) + " m, beyond the accepted +-" +
                                  number(kMaxCoordinate) + " m");
}

}  // namespace ompl_dqn::maps
