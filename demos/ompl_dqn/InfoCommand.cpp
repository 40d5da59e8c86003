// ompl_dqn info MAP: what a map file holds once read as the other commands read it: size, resolution,
// origin and extent, cell counts, the z band used for an OctoMap, the largest connected free region, and a
// few free cells in cells and in metres to start from.

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <queue>
#include <sstream>

#include "Cli.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/MapFile.h"

namespace ompl_dqn::cli {

namespace {

// The free cells of the largest 8-connected region (moves that do not cut an obstacle's corner, as every
// planner here moves), in row-major order.
std::vector<maps::Cell> largestFreeRegion(const maps::OccupancyGrid& g) {
  std::vector<int> label(g.size(), -1);
  std::vector<maps::Cell> best, region;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      if (!g.isFree(x, y) || label[g.index(x, y)] >= 0) continue;
      region.clear();
      std::queue<maps::Cell> open;
      open.push({x, y});
      label[g.index(x, y)] = 1;
      while (!open.empty()) {
        const maps::Cell c = open.front();
        open.pop();
        region.push_back(c);
        for (int a = 0; a < 8; ++a) {
          const maps::Cell n{c.x + maps::kMoveDx[a], c.y + maps::kMoveDy[a]};
          if (!maps::moveAllowed(g, c, maps::kMoveDx[a], maps::kMoveDy[a]) || label[g.index(n.x, n.y)] >= 0)
            continue;
          label[g.index(n.x, n.y)] = 1;
          open.push(n);
        }
      }
      if (region.size() > best.size()) best.swap(region);
    }
  std::sort(best.begin(), best.end(),
            [&](const maps::Cell& a, const maps::Cell& b) { return g.index(a.x, a.y) < g.index(b.x, b.y); });
  return best;
}

}  // namespace

int infoCommand(const std::vector<std::string>& args) {
  po::options_description o("Options");
  o.add_options()("map", po::value<std::string>()->required(),
                  (std::string("map file (") + maps::supportedMapExtensions() + ")").c_str());
  addRanged<long long>(o, "cells", 0, 1000, 5, "free cells of the largest region to list, spread over it");
  o.add(projectionOptions());
  po::positional_options_description pos;
  pos.add("map", 1);
  po::variables_map vm;
  if (!parse("info", "MAP [--cells K] [--zmin Z --zmax Z --robot-height H --unknown-free --inflate R]", o,
             pos, args, vm))
    return 0;
  const std::string file = vm["map"].as<std::string>();
  const maps::LoadedMap m = maps::loadMap(file, projectionFrom(vm));
  const maps::OccupancyGrid& g = m.grid;
  const auto metres = [&](double v) { return maps::metreText(g, v); };
  const maps::WorldPoint lo = g.origin(), hi = g.upperCorner();
  std::cout << std::setprecision(6);
  std::cout << "map: " << file << "\n"
            << "size: " << g.width() << " x " << g.height() << " cells\n"
            << "resolution: " << metres(g.resolution()) << " m a cell\n"
            << "origin (lower-left corner of cell (0, 0)): " << maps::metreText(g, lo) << "\n"
            << "extent: x [" << metres(lo.x) << ", " << metres(hi.x) << ") m, y [" << metres(lo.y) << ", "
            << metres(hi.y) << ") m\n"
            << "cells: " << g.count(maps::CellState::Free) << " free, " << g.count(maps::CellState::Occupied)
            << " occupied, " << g.count(maps::CellState::Unknown) << " unknown\n";
  if (m.band) {
    const maps::ZBandUsed& b = *m.band;
    std::cout << "z band: [" << heightText(b.zmin) << ", " << heightText(b.zmax) << ") m";
    if (b.floorDetected)
      std::cout << " (from the floor found at z = " << heightText(b.floorTop) << " m, + --robot-height)";
    else if (std::isinf(b.zmin) && std::isinf(b.zmax))
      std::cout << " (no floor found: the whole height)";
    else
      std::cout << " (given)";
    std::cout << "\nobserved cells in the band: " << b.known << ", of them free: " << b.free;
    if (b.known > 0)
      std::cout << " (" << 100.0 * static_cast<double>(b.free) / static_cast<double>(b.known) << " %)";
    if (static_cast<double>(b.free) < 0.05 * static_cast<double>(b.known) || b.known == 0)
      std::cout << " -- warning: almost nothing is free in this band; try --zmin/--zmax";
    std::cout << "\n";
  }
  std::cout << "cell numbering: " << m.cells.describe() << " (as --start/--goal take cells)\n";
  if (m.start && m.goal)
    std::cout << "start and goal in the file: " << cellText(g, m.cells, *m.start) << ", "
              << cellText(g, m.cells, *m.goal) << "\n";
  const std::vector<maps::Cell> region = largestFreeRegion(g);
  std::cout << "largest connected free region: " << region.size() << " cells\n";
  const auto k = static_cast<std::size_t>(vm["cells"].as<long long>());
  if (!region.empty() && k > 0) {
    std::cout << "free cells in it (cells for --start/--goal, their centres for --start-m/--goal-m):\n";
    const std::size_t n = std::min(k, region.size());
    for (std::size_t i = 0; i < n; ++i) {
      const maps::Cell& c = region[n == 1 ? 0 : i * (region.size() - 1) / (n - 1)];
      std::cout << "  " << cellText(g, m.cells, c) << "\n";
    }
  }
  return 0;
}

}  // namespace ompl_dqn::cli
