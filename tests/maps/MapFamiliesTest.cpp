#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../ExpectError.h"
#include "TempDir.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/OctoMapProjection.h"
#include "ompl_dqn/maps/Render.h"

using namespace ompl_dqn::maps;

namespace {

MapFamilyOptions sized(int width, int height) {
  MapFamilyOptions o;
  o.width = width;
  o.height = height;
  return o;
}

// True when the w x w square with lower corner (x0, y0) is free.
bool freeSquare(const OccupancyGrid& g, int x0, int y0, int w) {
  for (int y = y0; y < y0 + w; ++y)
    for (int x = x0; x < x0 + w; ++x)
      if (!g.isFree(x, y)) return false;
  return true;
}

// True when some free w x w square contains (x, y).
bool inFreeSquare(const OccupancyGrid& g, int x, int y, int w) {
  for (int y0 = y - w + 1; y0 <= y; ++y0)
    for (int x0 = x - w + 1; x0 <= x; ++x0)
      if (freeSquare(g, x0, y0, w)) return true;
  return false;
}

// Every free cell reachable from the first free one, as Dijkstra finds it.
bool connected(const OccupancyGrid& g) {
  std::size_t first = 0;
  while (first < g.size() && g.cells()[first] != CellState::Free) ++first;
  const std::vector<double> d = GridSearch().distancesFrom(g, g.cellOf(first));
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.cells()[i] == CellState::Free && !std::isfinite(d[i])) return false;
  return true;
}

std::size_t largestComponent(const OccupancyGrid& g) {
  std::vector<std::size_t> size;
  for (int l : freeComponents(g))
    if (l >= 0) {
      if (static_cast<std::size_t>(l) >= size.size()) size.resize(l + 1, 0);
      ++size[l];
    }
  return size.empty() ? 0 : *std::max_element(size.begin(), size.end());
}

}  // namespace

TEST(MapFamilies, NamesParseBackAndUnknownNamesAreRejected) {
  for (MapFamily f : allMapFamilies()) EXPECT_EQ(parseMapFamily(mapFamilyName(f)), f);
  expectErrorNaming<InvalidArgument>([] { parseMapFamily("forest"); }, {"family", "'forest'", "offices"});
}

TEST(MapFamilies, BadOptionsNameTheOption) {
  const auto rejects = [](const char* option, auto set) {
    MapFamilyOptions o;
    set(o);
    expectErrorNaming<InvalidArgument>([&] { o.validate(); }, {std::string("option ") + option});
    Rng rng(1);
    EXPECT_THROW(generateMapFamily(MapFamily::Random, o, rng), InvalidArgument);
  };
  rejects("width", [](MapFamilyOptions& o) { o.width = 15; });
  rejects("height", [](MapFamilyOptions& o) { o.height = kMaxFamilySide + 1; });
  rejects("resolution", [](MapFamilyOptions& o) { o.resolution = 0.0; });
  rejects("density", [](MapFamilyOptions& o) { o.density = 0.36; });
  rejects("density", [](MapFamilyOptions& o) { o.density = std::nan(""); });
  rejects("roomSize", [](MapFamilyOptions& o) { o.roomSize = 5; });
  rejects("doorWidth", [](MapFamilyOptions& o) { o.doorWidth = 10; });  // roomSize 12: at most 9
  rejects("corridorWidth", [](MapFamilyOptions& o) { o.corridorWidth = 5; });
  rejects("loops", [](MapFamilyOptions& o) { o.loops = -0.1; });
  rejects("clutter", [](MapFamilyOptions& o) { o.clutter = 0.6; });
}

TEST(MapFamilies, SameSeedSameMapDifferentSeedDifferentMap) {
  for (MapFamily f : allMapFamilies()) {
    Rng a(7), b(7), c(8);
    const OccupancyGrid ga = generateMapFamily(f, sized(48, 40), a);
    EXPECT_EQ(ga.width(), 48);
    EXPECT_EQ(ga.height(), 40);
    EXPECT_EQ(ga, generateMapFamily(f, sized(48, 40), b)) << mapFamilyName(f);
    EXPECT_NE(ga, generateMapFamily(f, sized(48, 40), c)) << mapFamilyName(f);
    EXPECT_EQ(ga.count(CellState::Unknown), 0u);
  }
}

TEST(MapFamilies, EveryMapHasTwoConnectedFreeCellsAtEverySizeAndExtremeOption) {
  std::vector<MapFamilyOptions> variants;
  for (int side : {16, 17, 31, 64, 128}) {
    MapFamilyOptions o = sized(side, side == 128 ? 16 : side);
    variants.push_back(o);
    o.density = 0.35;
    o.corridorWidth = 4;
    o.roomSize = 6;
    o.doorWidth = 3;
    o.loops = 0.0;
    o.clutter = 0.5;
    variants.push_back(o);
    o.roomSize = 64;
    o.doorWidth = 1;
    o.loops = 1.0;
    variants.push_back(o);
  }
  Rng rng(3);
  for (MapFamily f : allMapFamilies())
    for (const MapFamilyOptions& o : variants)
      for (int k = 0; k < 5; ++k) {
        const OccupancyGrid g = generateMapFamily(f, o, rng);
        EXPECT_GE(largestComponent(g), 2u) << mapFamilyName(f) << " " << o.width << " x " << o.height;
        if (f != MapFamily::Random) {
          EXPECT_TRUE(connected(g)) << mapFamilyName(f) << " " << o.width << " x " << o.height;
        }
      }
}

TEST(MapFamilies, RandomDensityWithinTwoPointsOfTheOption) {
  Rng rng(11);
  for (double density : {0.05, 0.2, 0.35}) {
    MapFamilyOptions o = sized(64, 64);
    o.density = density;
    const OccupancyGrid g = generateMapFamily(MapFamily::Random, o, rng);
    const double measured = static_cast<double>(g.count(CellState::Occupied)) / g.size();
    EXPECT_NEAR(measured, density, 0.02);
  }
}

TEST(MapFamilies, MazeCorridorsHaveTheRequestedWidth) {
  Rng rng(5);
  for (MapFamily f : {MapFamily::Mazes, MapFamily::Corridors})
    for (int w = 1; w <= 4; ++w) {
      MapFamilyOptions o = sized(64, 50);
      o.corridorWidth = w;
      const OccupancyGrid g = generateMapFamily(f, o, rng);
      bool wider = false;
      for (int y = 0; y < g.height(); ++y)
        for (int x = 0; x < g.width(); ++x) {
          if (g.isFree(x, y)) {
            EXPECT_TRUE(inFreeSquare(g, x, y, w)) << mapFamilyName(f) << " w " << w;
          }
          wider = wider || freeSquare(g, x, y, w + 1);
        }
      EXPECT_FALSE(wider) << mapFamilyName(f) << ": a free square wider than " << w;
    }
}

TEST(MapFamilies, PerfectMazeHasOneFewerPassageThanCellsAndCorridorsHaveLoops) {
  // A perfect maze is a tree: with width-1 corridors, free cells = lattice cells + passages and passages =
  // lattice cells - 1. Corridors open more walls than that.
  MapFamilyOptions o = sized(33, 33);  // a 16 x 16 lattice of pitch 2
  Rng a(9), b(9);
  const OccupancyGrid perfect = generateMapFamily(MapFamily::Mazes, o, a);
  EXPECT_EQ(perfect.count(CellState::Free), 256u + 255u);
  o.loops = 0.5;
  const OccupancyGrid loops = generateMapFamily(MapFamily::Corridors, o, b);
  EXPECT_GT(loops.count(CellState::Free), 256u + 255u + 50u);
}

TEST(MapFamilies, RoomsAreConnectedThroughDoorsInOneCellWalls) {
  Rng rng(13);
  for (int k = 0; k < 20; ++k) {
    MapFamilyOptions o = sized(16 + 7 * k, 128 - 5 * k);
    o.loops = 0.0;
    const OccupancyGrid g = generateMapFamily(MapFamily::Rooms, o, rng);
    EXPECT_TRUE(connected(g)) << o.width << " x " << o.height;
  }
  // 60 x 36 at room size 12: walls at x = 12, 24, 36, 48 and y = 12, 24, each one cell thick.
  MapFamilyOptions o = sized(60, 36);
  const OccupancyGrid g = generateMapFamily(MapFamily::Rooms, o, rng);
  for (int x : {11, 13, 23, 25, 47, 49})
    for (int y : {0, 5, 35}) EXPECT_TRUE(g.isFree(x, y)) << x << ", " << y;
  for (int y : {0, 5, 11, 13, 35}) EXPECT_TRUE(g.isFree(0, y) && g.isFree(59, y));
  EXPECT_EQ(g.at(12, 12), CellState::Occupied);  // wall crossings are never doors
  EXPECT_EQ(g.at(48, 24), CellState::Occupied);
}

TEST(MapFamilies, OfficesAreTheRoomsPlusFurniture) {
  MapFamilyOptions o = sized(64, 48);
  o.clutter = 0.0;
  Rng a(21), b(21), c(21);
  const OccupancyGrid rooms = generateMapFamily(MapFamily::Rooms, o, a);
  EXPECT_EQ(generateMapFamily(MapFamily::Offices, o, b), rooms);  // the room layout comes first
  o.clutter = 0.3;
  const OccupancyGrid offices = generateMapFamily(MapFamily::Offices, o, c);
  for (std::size_t i = 0; i < rooms.size(); ++i)
    if (rooms.cells()[i] == CellState::Occupied) {
      EXPECT_EQ(offices.cells()[i], CellState::Occupied);
    }
  const double added = static_cast<double>(offices.count(CellState::Occupied)) -
                       static_cast<double>(rooms.count(CellState::Occupied));
  // 20 rooms of about 11 x 11 interior, 9 x 9 inner area each: at least 30 % of 20 * 81 cells of furniture.
  EXPECT_GE(added, 0.3 * 20 * 81 * 0.9);
  EXPECT_TRUE(connected(offices));
}

TEST(MapFamilies, DrawQueryGivesConnectedFreeEndpointsAtLeastMinDistanceApart) {
  Rng rng(17);
  GridSearch search;
  for (MapFamily f : allMapFamilies()) {
    const OccupancyGrid g = generateMapFamily(f, sized(64, 64), rng);
    int octants[8] = {};
    for (double minDistance : {0.0, 1.0, 10.0, 40.0})
      for (int k = 0; k < 25; ++k) {
        const Query q = drawQuery(g, rng, minDistance);
        EXPECT_TRUE(g.isFree(q.start));
        EXPECT_TRUE(g.isFree(q.goal));
        EXPECT_NE(q.start, q.goal);
        EXPECT_GE(octileDistance(q.start, q.goal), minDistance);
        EXPECT_TRUE(search.astar(g, q.start, q.goal).solved()) << mapFamilyName(f);
        const double angle = std::atan2(q.goal.y - q.start.y, q.goal.x - q.start.x);
        ++octants[static_cast<int>(std::floor((angle + M_PI) / (M_PI / 4))) % 8];
      }
    for (int n : octants) EXPECT_GT(n, 0) << mapFamilyName(f) << ": a direction never drawn";
  }
}

TEST(MapFamilies, DrawQueryRejectsImpossibleDistances) {
  Rng rng(1);
  const OccupancyGrid g = generateMapFamily(MapFamily::Rooms, sized(16, 16), rng);
  expectErrorNaming<InvalidArgument>([&] { drawQuery(g, rng, 100.0); }, {"drawQuery", "100"});
  expectErrorNaming<InvalidArgument>([&] { drawQuery(g, rng, -1.0); }, {"minDistance"});
  OccupancyGrid blocked(16, 16, 1.0, {}, CellState::Occupied);
  blocked.set(3, 3, CellState::Free);
  EXPECT_THROW(drawQuery(blocked, rng, 0.0), InvalidArgument);  // one free cell: no pair
}

TEST(MapFamilies, EveryFamilySurvivesBtWriteAndProjectionCellForCell) {
  TempDir dir;
  Rng rng(23);
  for (double resolution : {1.0, 0.08})
    for (MapFamily f : allMapFamilies()) {
      MapFamilyOptions o = sized(96, 64);
      o.resolution = resolution;
      const OccupancyGrid g = generateMapFamily(f, o, rng);
      const std::string file = dir.file(mapFamilyName(f) + ".bt");
      writeOctoMap(g, file);
      EXPECT_EQ(readOctoMap(file), g) << mapFamilyName(f) << " at " << resolution;
    }
}

TEST(MapFamilies, RendersOnePngOfEachFamilyForInspection) {
  // Written next to the test binary (the build tree) so a person can look at them; not compared.
  Rng rng(2);
  for (MapFamily f : allMapFamilies()) {
    MapFamilyOptions o = sized(96, 64);
    o.corridorWidth = 2;
    const OccupancyGrid g = generateMapFamily(f, o, rng);
    RenderOptions options;
    options.title = mapFamilyName(f);
    const Query q = drawQuery(g, rng, 40.0);
    options.start = q.start;
    options.goal = q.goal;
    // Beside the binary itself, wherever the test is run from (never into the working directory).
    const std::string file = (std::filesystem::read_symlink("/proc/self/exe").parent_path() /
                              ("map_family_" + mapFamilyName(f) + ".png"))
                                 .string();
    renderPng(g, file, options);
    std::ifstream in(file, std::ios::binary);
    char signature[4] = {};
    in.read(signature, 4);
    EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  }
}
