#include "ompl_dqn/maps/MovingAI.h"

#include <sstream>

#include "TextReader.h"
#include "ompl_dqn/maps/GridLimits.h"

namespace ompl_dqn::maps {

using detail::parseDouble;
using detail::parseInt;
using detail::splitWords;

OccupancyGrid readMovingAIMap(const std::string& file) {
  detail::checkFirstWord(file, {"type", "height", "width", "map"}, "a MovingAI .map file");
  const std::vector<std::string> lines = detail::readLines(file);
  int width = -1, height = -1;
  std::size_t row0 = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto words = splitWords(lines[i]);
    if (words.empty()) continue;
    if (words[0] == "type") {
      if (words.size() != 2 || words[1] != "octile")
        throw FormatError(file, i + 1, true, "expected 'type octile'");
    } else if (words[0] == "height" && words.size() == 2) {
      height = parseInt(file, i + 1, words[1], "height");
    } else if (words[0] == "width" && words.size() == 2) {
      width = parseInt(file, i + 1, words[1], "width");
    } else if (words[0] == "map" && words.size() == 1) {
      row0 = i + 1;
      break;
    } else {
      throw FormatError(file, i + 1, true,
                        "expected 'type', 'height', 'width' or 'map', got " + quoteExcerpt(lines[i]));
    }
  }
  if (row0 == 0) throw FormatError(file, "no 'map' line: not a MovingAI .map file");
  if (width <= 0 || height <= 0) throw FormatError(file, "header must give a positive width and height");
  checkGridSize(file, width, height);
  if (lines.size() < row0 + height)
    throw FormatError(
        file, lines.size(), true,
        "header says " + std::to_string(height) + " rows, file has " + std::to_string(lines.size() - row0));
  OccupancyGrid grid(width, height);
  for (int r = 0; r < height; ++r) {
    const std::string& line = lines[row0 + r];
    if (static_cast<int>(line.size()) != width)
      throw FormatError(
          file, row0 + r + 1, true,
          "row has " + std::to_string(line.size()) + " cells, header says " + std::to_string(width));
    for (int x = 0; x < width; ++x) {
      const char c = line[x];
      CellState s;
      if (c == '.' || c == 'G' || c == 'S')
        s = CellState::Free;
      else if (c == '@' || c == 'O' || c == 'T' || c == 'W')
        s = CellState::Occupied;
      else
        throw FormatError(
            file, row0 + r + 1, true,
            "unknown terrain " + quoteExcerpt(std::string(1, c)) + " in column " + std::to_string(x + 1));
      grid.set(x, height - 1 - r, s);
    }
  }
  for (std::size_t i = row0 + height; i < lines.size(); ++i)
    if (!splitWords(lines[i]).empty())
      throw FormatError(file, i + 1, true, "more rows than the header's " + std::to_string(height));
  return grid;
}

std::vector<Scenario> readMovingAIScenarios(const std::string& file) {
  const std::vector<std::string> lines = detail::readLines(file);
  std::vector<Scenario> out;
  std::size_t first = 0;
  if (!lines.empty()) {
    const auto words = splitWords(lines[0]);
    if (words.size() == 2 && words[0] == "version") first = 1;
  }
  for (std::size_t i = first; i < lines.size(); ++i) {
    if (splitWords(lines[i]).empty()) continue;
    std::vector<std::string> f;
    std::stringstream s(lines[i]);
    std::string field;
    while (std::getline(s, field, '\t')) f.push_back(field);
    if (f.size() != 9) f = splitWords(lines[i]);  // tolerate blank-separated files
    if (f.size() != 9)
      throw FormatError(file, i + 1, true, "expected 9 fields, got " + std::to_string(f.size()));
    Scenario sc;
    const std::size_t ln = i + 1;
    sc.bucket = parseInt(file, ln, f[0], "bucket");
    sc.map = f[1];
    sc.mapWidth = parseInt(file, ln, f[2], "map width");
    sc.mapHeight = parseInt(file, ln, f[3], "map height");
    if (sc.mapWidth <= 0 || sc.mapHeight <= 0) throw FormatError(file, ln, true, "map size must be positive");
    const int sx = parseInt(file, ln, f[4], "start x"), sy = parseInt(file, ln, f[5], "start y");
    const int gx = parseInt(file, ln, f[6], "goal x"), gy = parseInt(file, ln, f[7], "goal y");
    const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < sc.mapWidth && y < sc.mapHeight; };
    if (!inside(sx, sy) || !inside(gx, gy))
      throw FormatError(file, ln, true, "start or goal outside the map");
    sc.start = {sx, sc.mapHeight - 1 - sy};
    sc.goal = {gx, sc.mapHeight - 1 - gy};
    sc.optimalLength = parseDouble(file, ln, f[8], "optimal length");
    sc.line = ln;
    out.push_back(sc);
  }
  if (out.empty()) throw FormatError(file, "no scenarios");
  return out;
}

}  // namespace ompl_dqn::maps
