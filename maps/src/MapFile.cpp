#include "ompl_dqn/maps/MapFile.h"

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/FileInput.h"
#include "ompl_dqn/maps/Image.h"
#include "ompl_dqn/maps/MovingAI.h"
#include "ompl_dqn/maps/OmplGridText.h"
#include "ompl_dqn/maps/RosMap.h"

namespace ompl_dqn::maps {

const char* supportedMapExtensions() { return ".bt .ot .yaml .yml .map .txt .pgm .ppm .png"; }

LoadedMap loadMap(const std::string& file, const OctoMapProjection& projection) {
  projection.validate();
  const std::string ext = fileExtension(file);
  LoadedMap m;
  if (ext == ".bt" || ext == ".ot") {
    ZBandUsed band;
    m.grid = readOctoMap(file, projection, &band);
    m.band = band;
    m.cells = {CellConvention::GridRows, m.grid.height()};
    return m;  // projection already applied unknown handling and inflation
  }
  CellConvention convention = CellConvention::GridRows;
  if (ext == ".yaml" || ext == ".yml") {
    m.grid = readRosMap(file);
  } else if (ext == ".map") {
    m.grid = readMovingAIMap(file);
    convention = CellConvention::RowsFromTop;
  } else if (ext == ".txt") {
    GridProblem p = readOmplGridText(file);
    m.grid = std::move(p.grid);
    m.start = p.start;
    m.goal = p.goal;
  } else if (ext == ".pgm" || ext == ".ppm" || ext == ".png") {
    m.grid = readImageMap(file);
    convention = CellConvention::RowsFromTop;
  } else {
    throw InvalidArgument(file + ": unknown map format '" + ext +
                          "' (supported: " + supportedMapExtensions() + ")");
  }
  m.cells = {convention, m.grid.height()};
  if (projection.unknownAsFree) replaceUnknown(m.grid, CellState::Free);
  inflate(m.grid, projection.inflateRadius);
  return m;
}

}  // namespace ompl_dqn::maps
