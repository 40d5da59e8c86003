#include "ompl_dqn/maps/MapFamilies.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridLimits.h"
#include "ompl_dqn/maps/GridSearch.h"

namespace ompl_dqn::maps {

namespace {

const std::vector<MapFamily> kFamilies = {MapFamily::Random, MapFamily::Rooms, MapFamily::Mazes,
                                          MapFamily::Corridors, MapFamily::Offices};

template <typename T>
void checkRange(const char* option, T value, T lo, T hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream s;
    s << "map family: option " << option << " must be in [" << lo << ", " << hi << "], got " << value;
    throw InvalidArgument(s.str());
  }
}

// A nx x ny lattice of nodes (maze cells or rooms) and which walls between neighbours are open.
struct Lattice {
  int nx{0};
  int ny{0};
  std::vector<char> openEast;   // node (i, j) to (i + 1, j), index j * nx + i
  std::vector<char> openNorth;  // node (i, j) to (i, j + 1), index j * nx + i
};

// A spanning tree of the lattice by a randomized depth-first search from a random node: a perfect maze.
Lattice spanningTree(int nx, int ny, Rng& rng) {
  Lattice lattice{nx, ny, std::vector<char>(nx * ny, 0), std::vector<char>(nx * ny, 0)};
  std::vector<char> visited(nx * ny, 0);
  std::vector<int> stack{static_cast<int>(uniformBelow(rng, nx * ny))};
  visited[stack.back()] = 1;
  while (!stack.empty()) {
    const int node = stack.back(), i = node % nx, j = node / nx;
    struct Step {
      int to;
      bool east;  // the wall opened is an east wall (else a north wall)
    } next[4];
    int count = 0;
    if (i + 1 < nx && !visited[node + 1]) next[count++] = {node + 1, true};
    if (i > 0 && !visited[node - 1]) next[count++] = {node - 1, true};
    if (j + 1 < ny && !visited[node + nx]) next[count++] = {node + nx, false};
    if (j > 0 && !visited[node - nx]) next[count++] = {node - nx, false};
    if (count == 0) {
      stack.pop_back();
      continue;
    }
    const Step step = next[uniformBelow(rng, count)];
    const int to = step.to;
    (step.east ? lattice.openEast : lattice.openNorth)[std::min(node, to)] = 1;
    visited[to] = 1;
    stack.push_back(to);
  }
  return lattice;
}

// Opens each closed wall between neighbouring nodes with probability p, making loops.
void openLoops(Lattice& lattice, double p, Rng& rng) {
  for (int j = 0; j < lattice.ny; ++j)
    for (int i = 0; i < lattice.nx; ++i) {
      const int node = j * lattice.nx + i;
      if (i + 1 < lattice.nx && !lattice.openEast[node] && uniform01(rng) < p) lattice.openEast[node] = 1;
      if (j + 1 < lattice.ny && !lattice.openNorth[node] && uniform01(rng) < p) lattice.openNorth[node] = 1;
    }
}

void fill(OccupancyGrid& grid, int x0, int y0, int w, int h, CellState state) {
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x) grid.set(x, y, state);
}

OccupancyGrid emptyGrid(const MapFamilyOptions& o, CellState fillState) {
  return OccupancyGrid(o.width, o.height, o.resolution, {}, fillState);
}

OccupancyGrid randomObstacles(const MapFamilyOptions& o, Rng& rng) {
  OccupancyGrid grid = emptyGrid(o, CellState::Free);
  std::vector<std::size_t> cells(grid.size());
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = i;
  const auto obstacles = static_cast<std::size_t>(std::lround(o.density * static_cast<double>(grid.size())));
  for (std::size_t k = 0; k < obstacles; ++k) {  // partial Fisher-Yates
    std::swap(cells[k], cells[k + uniformBelow(rng, cells.size() - k)]);
    grid.set(grid.cellOf(cells[k]), CellState::Occupied);
  }
  return grid;
}

// Maze cells of width w on a lattice of pitch w + 1 (one-cell walls), centred in the grid; cells outside
// the lattice stay occupied.
OccupancyGrid maze(const MapFamilyOptions& o, double loops, Rng& rng) {
  OccupancyGrid grid = emptyGrid(o, CellState::Occupied);
  const int w = o.corridorWidth, pitch = w + 1;
  const int nx = (o.width - 1) / pitch, ny = (o.height - 1) / pitch;
  const int mx = 1 + (o.width - 1 - nx * pitch) / 2, my = 1 + (o.height - 1 - ny * pitch) / 2;
  Lattice lattice = spanningTree(nx, ny, rng);
  openLoops(lattice, loops, rng);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int x0 = mx + i * pitch, y0 = my + j * pitch, node = j * nx + i;
      fill(grid, x0, y0, w, w, CellState::Free);
      if (lattice.openEast[node]) fill(grid, x0 + w, y0, 1, w, CellState::Free);
      if (lattice.openNorth[node]) fill(grid, x0, y0 + w, w, 1, CellState::Free);
    }
  return grid;
}

// Wall positions along a side of n cells split into rooms of about roomSize: -1, the inner walls, n.
std::vector<int> wallPositions(int n, int roomSize) {
  const int rooms = std::max(1, (n + roomSize / 2) / roomSize);
  std::vector<int> walls{-1};
  for (int k = 1; k < rooms; ++k) walls.push_back(k * n / rooms);
  walls.push_back(n);
  return walls;
}

// A door of up to doorWidth cells at a random place in the wall segment of cells (lo, hi) exclusive.
int doorStart(int lo, int hi, int doorWidth, Rng& rng, int& width) {
  const int length = hi - lo - 1;
  width = std::min(doorWidth, length);
  return lo + 1 + static_cast<int>(uniformBelow(rng, length - width + 1));
}

struct RoomLayout {
  OccupancyGrid grid;
  std::vector<int> wallX, wallY;  // -1, inner walls, width (height)
};

// Rooms with one-cell walls, joined by a door wherever the spanning tree (plus loops) opens their wall.
RoomLayout rooms(const MapFamilyOptions& o, Rng& rng) {
  RoomLayout layout{emptyGrid(o, CellState::Free), wallPositions(o.width, o.roomSize),
                    wallPositions(o.height, o.roomSize)};
  const auto& wx = layout.wallX;
  const auto& wy = layout.wallY;
  OccupancyGrid& grid = layout.grid;
  const int nx = static_cast<int>(wx.size()) - 1, ny = static_cast<int>(wy.size()) - 1;
  for (int k = 1; k < nx; ++k) fill(grid, wx[k], 0, 1, o.height, CellState::Occupied);
  for (int k = 1; k < ny; ++k) fill(grid, 0, wy[k], o.width, 1, CellState::Occupied);
  Lattice lattice = spanningTree(nx, ny, rng);
  openLoops(lattice, o.loops, rng);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int node = j * nx + i;
      int width = 0;
      if (lattice.openEast[node]) {
        const int y = doorStart(wy[j], wy[j + 1], o.doorWidth, rng, width);
        fill(grid, wx[i + 1], y, 1, width, CellState::Free);
      }
      if (lattice.openNorth[node]) {
        const int x = doorStart(wx[i], wx[i + 1], o.doorWidth, rng, width);
        fill(grid, x, wy[j + 1], width, 1, CellState::Free);
      }
    }
  return layout;
}

// Closes every free cell outside the largest component (the first one on a tie).
void keepLargestComponent(OccupancyGrid& grid) {
  const std::vector<int> label = freeComponents(grid);
  std::vector<std::size_t> size;
  for (int l : label)
    if (l >= 0) {
      if (static_cast<std::size_t>(l) >= size.size()) size.resize(l + 1, 0);
      ++size[l];
    }
  const int keep = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0 && label[i] != keep) grid.set(grid.cellOf(i), CellState::Occupied);
}

// Furniture blocks of 1..4 x 1..4 cells inside each room, one cell away from its walls so the aisle along
// them keeps every door reachable; pockets the blocks enclose become furniture too.
OccupancyGrid offices(const MapFamilyOptions& o, Rng& rng) {
  RoomLayout layout = rooms(o, rng);
  OccupancyGrid& grid = layout.grid;
  for (std::size_t j = 0; j + 1 < layout.wallY.size(); ++j)
    for (std::size_t i = 0; i + 1 < layout.wallX.size(); ++i) {
      const int x0 = layout.wallX[i] + 2, y0 = layout.wallY[j] + 2;
      const int w = layout.wallX[i + 1] - x0 - 1, h = layout.wallY[j + 1] - y0 - 1;
      if (w < 1 || h < 1) continue;
      const double target = o.clutter * w * h;
      int covered = 0;
      for (int attempt = 0; attempt < 4 * w * h && covered < target; ++attempt) {
        const int bw = 1 + static_cast<int>(uniformBelow(rng, std::min(4, w)));
        const int bh = 1 + static_cast<int>(uniformBelow(rng, std::min(4, h)));
        const int bx = x0 + static_cast<int>(uniformBelow(rng, w - bw + 1));
        const int by = y0 + static_cast<int>(uniformBelow(rng, h - bh + 1));
        for (int y = by; y < by + bh; ++y)
          for (int x = bx; x < bx + bw; ++x)
            if (grid.isFree(x, y)) {
              grid.set(x, y, CellState::Occupied);
              ++covered;
            }
      }
    }
  keepLargestComponent(grid);
  return grid;
}

}  // namespace

const std::vector<MapFamily>& allMapFamilies() { return kFamilies; }

std::string mapFamilyName(MapFamily family) {
  switch (family) {
    case MapFamily::Random:
      return "random";
    case MapFamily::Rooms:
      return "rooms";
    case MapFamily::Mazes:
      return "mazes";
    case MapFamily::Corridors:
      return "corridors";
    case MapFamily::Offices:
      return "offices";
  }
  return "?";
}

MapFamily parseMapFamily(const std::string& name) {
  std::string names;
  for (MapFamily f : kFamilies) {
    if (mapFamilyName(f) == name) return f;
    names += (names.empty() ? "" : ", ") + mapFamilyName(f);
  }
  throw InvalidArgument("map family: option family must be one of " + names + ", got " + quoteExcerpt(name));
}

void MapFamilyOptions::validate() const {
  checkRange("width", width, kMinFamilySide, kMaxFamilySide);
  checkRange("height", height, kMinFamilySide, kMaxFamilySide);
  checkRange("resolution", resolution, kMinResolution, kMaxResolution);
  checkRange("density", density, 0.05, 0.35);
  checkRange("roomSize", roomSize, 6, 64);
  checkRange("doorWidth", doorWidth, 1, roomSize - 3);
  checkRange("corridorWidth", corridorWidth, 1, 4);
  checkRange("loops", loops, 0.0, 1.0);
  checkRange("clutter", clutter, 0.0, 0.5);
}

OccupancyGrid generateMapFamily(MapFamily family, const MapFamilyOptions& options, Rng& rng) {
  options.validate();
  OccupancyGrid grid;
  switch (family) {
    case MapFamily::Random:
      grid = randomObstacles(options, rng);
      break;
    case MapFamily::Rooms:
      grid = rooms(options, rng).grid;
      break;
    case MapFamily::Mazes:
      grid = maze(options, 0.0, rng);
      break;
    case MapFamily::Corridors:
      grid = maze(options, options.loops, rng);
      break;
    case MapFamily::Offices:
      grid = offices(options, rng);
      break;
  }
  if (!hasTwoConnectedFreeCells(grid))
    throw InvalidArgument("map family " + mapFamilyName(family) +
                          ": the map drawn has no two connected free cells");
  return grid;
}

OccupancyGrid generateMapFamily(const std::string& name, const MapFamilyOptions& options, Rng& rng) {
  return generateMapFamily(parseMapFamily(name), options, rng);
}

std::vector<int> freeComponents(const OccupancyGrid& grid) {
  std::vector<int> label(grid.size(), -1);
  std::vector<std::size_t> queue;
  int next = 0;
  for (std::size_t seed = 0; seed < grid.size(); ++seed) {
    if (label[seed] >= 0 || grid.cells()[seed] != CellState::Free) continue;
    label[seed] = next;
    queue.assign(1, seed);
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Cell c = grid.cellOf(queue[head]);
      for (int m = 0; m < 8; m += 2) {  // N, E, S, W
        const Cell n{c.x + kMoveDx[m], c.y + kMoveDy[m]};
        if (!grid.isFree(n) || label[grid.index(n.x, n.y)] >= 0) continue;
        label[grid.index(n.x, n.y)] = next;
        queue.push_back(grid.index(n.x, n.y));
      }
    }
    ++next;
  }
  return label;
}

Query drawQuery(const OccupancyGrid& grid, Rng& rng, double minDistance) {
  if (!(minDistance >= 0.0) || !std::isfinite(minDistance))
    throw InvalidArgument("drawQuery: minDistance must be finite and >= 0");
  const std::vector<int> label = freeComponents(grid);
  std::vector<std::size_t> free, goals;
  for (std::size_t i = 0; i < label.size(); ++i)
    if (label[i] >= 0) free.push_back(i);
  for (int attempt = 0; attempt < 64 && !free.empty(); ++attempt) {
    const std::size_t s = free[uniformBelow(rng, free.size())];
    const Cell start = grid.cellOf(s);
    goals.clear();
    for (std::size_t g : free)
      if (g != s && label[g] == label[s] && octileDistance(start, grid.cellOf(g)) >= minDistance)
        goals.push_back(g);
    if (!goals.empty()) return {start, grid.cellOf(goals[uniformBelow(rng, goals.size())])};
  }
  std::ostringstream s;
  s << "drawQuery: no start of 64 drawn has a connected free goal at least " << minDistance << " cells away";
  throw InvalidArgument(s.str());
}

bool hasTwoConnectedFreeCells(const OccupancyGrid& grid) {
  const std::vector<int> label = freeComponents(grid);
  std::vector<char> seen;
  for (int l : label)
    if (l >= 0) {
      if (static_cast<std::size_t>(l) >= seen.size()) seen.resize(l + 1, 0);
      if (seen[l]) return true;
      seen[l] = 1;
    }
  return false;
}

}  // namespace ompl_dqn::maps
