#include "ompl_dqn/maps/OmplGridText.h"

#include "TextReader.h"
#include "ompl_dqn/maps/GridLimits.h"

namespace ompl_dqn::maps {

using detail::parseInt;

GridProblem readOmplGridText(const std::string& file) {
  detail::checkFirstWord(file, {"discretization(cells):", "start(cells):", "end(cells):", "environment:"},
                         "an OMPL grid text file");
  const std::vector<std::string> lines = detail::readLines(file);
  int width = -1, height = -1;
  bool haveStart = false, haveGoal = false, haveEnv = false;
  GridProblem p;
  for (std::size_t i = 0; i < lines.size() && !haveEnv; ++i) {
    const auto w = detail::splitWords(lines[i]);
    if (w.empty()) continue;
    const std::size_t ln = i + 1;
    if (w[0] == "discretization(cells):" && w.size() == 3) {
      width = parseInt(file, ln, w[1], "width");
      height = parseInt(file, ln, w[2], "height");
      if (width <= 0 || height <= 0) throw FormatError(file, ln, true, "grid size must be positive");
      checkGridSize(file, width, height);
    } else if (w[0] == "start(cells):" && w.size() == 3) {
      p.start = {parseInt(file, ln, w[1], "start x"), parseInt(file, ln, w[2], "start y")};
      haveStart = true;
    } else if (w[0] == "end(cells):" && w.size() == 3) {
      p.goal = {parseInt(file, ln, w[1], "goal x"), parseInt(file, ln, w[2], "goal y")};
      haveGoal = true;
    } else if (w[0] == "environment:" && w.size() == 1) {
      if (width < 0) throw FormatError(file, ln, true, "'environment:' before 'discretization(cells):'");
      // W*H values follow, x-major (the first H values are column x = 0), as in OMPL's loader. Each takes at
      // least a byte: a header claiming more cells than the file can hold is refused before allocating.
      const std::size_t total = static_cast<std::size_t>(width) * height;
      std::size_t bytesLeft = 0;
      for (std::size_t j = i + 1; j < lines.size(); ++j) bytesLeft += lines[j].size() + 1;
      if (bytesLeft < total)
        throw FormatError(file, lines.size(), true,
                          "truncated: the header says " + std::to_string(width) + " x " +
                              std::to_string(height) + " = " + std::to_string(total) +
                              " cells, the file has " + std::to_string(bytesLeft) + " bytes of values");
      p.grid = OccupancyGrid(width, height);
      std::size_t n = 0;
      for (std::size_t j = i + 1; j < lines.size(); ++j)
        for (const std::string& tok : detail::splitWords(lines[j])) {
          if (n == total) throw FormatError(file, j + 1, true, "more values than " + std::to_string(total));
          if (tok != "0" && tok != "1")
            throw FormatError(file, j + 1, true,
                              "expected 0 (free) or 1 (obstacle), got " + quoteExcerpt(tok));
          const int x = static_cast<int>(n / height), y = static_cast<int>(n % height);
          p.grid.set(x, y, tok == "1" ? CellState::Occupied : CellState::Free);
          ++n;
        }
      if (n != total)
        throw FormatError(file, lines.size(), true,
                          "header says " + std::to_string(width) + " x " + std::to_string(height) + " = " +
                              std::to_string(total) + " cells, file has " + std::to_string(n));
      haveEnv = true;
    } else {
      throw FormatError(file, ln, true, "unexpected line " + quoteExcerpt(lines[i]));
    }
  }
  if (!haveEnv) throw FormatError(file, "no 'environment:' section: not an OMPL grid text file");
  if (!haveStart || !haveGoal) throw FormatError(file, "missing 'start(cells):' or 'end(cells):'");
  if (!p.grid.inBounds(p.start)) throw FormatError(file, "start cell is outside the grid");
  if (!p.grid.inBounds(p.goal)) throw FormatError(file, "end cell is outside the grid");
  return p;
}

}  // namespace ompl_dqn::maps
