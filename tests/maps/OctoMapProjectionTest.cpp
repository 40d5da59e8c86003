#include <gtest/gtest.h>
#include <octomap/CountingOcTree.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "../ExpectError.h"
#include "TempDir.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/OctoMapProjection.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn::maps;

namespace {

// Resolution 0.5. Voxel centres (x, y, z) and occupancy:
//   A (0.25, 0.25, 0.25) occupied     B (0.75, 0.25, 0.25) free
//   C (1.25, 0.25, 2.25) occupied, above the band [0, 1)
//   D (1.25, 0.75, 0.25) free         E (0.25, 0.75, 0.75) occupied
// The grid spans x [0, 1.5) and y [0, 1): 3 x 2 cells.
std::string handBuiltTree(const TempDir& dir) {
  octomap::OcTree tree(0.5);
  tree.updateNode(octomap::point3d(0.25f, 0.25f, 0.25f), true);
  tree.updateNode(octomap::point3d(0.75f, 0.25f, 0.25f), false);
  tree.updateNode(octomap::point3d(1.25f, 0.25f, 2.25f), true);
  tree.updateNode(octomap::point3d(1.25f, 0.75f, 0.25f), false);
  tree.updateNode(octomap::point3d(0.25f, 0.75f, 0.75f), true);
  const std::string file = dir.file("hand.bt");
  EXPECT_TRUE(tree.writeBinary(file));
  return file;
}

}  // namespace

TEST(OctoMapProjection, ZBandGivesExactCells) {
  TempDir dir;
  const std::string file = handBuiltTree(dir);
  OctoMapProjection band;
  band.zmin = 0.0;
  band.zmax = 1.0;
  const OccupancyGrid g = readOctoMap(file, band);
  ASSERT_EQ(g.width(), 3);
  ASSERT_EQ(g.height(), 2);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
  EXPECT_DOUBLE_EQ(g.origin().x, 0.0);
  EXPECT_DOUBLE_EQ(g.origin().y, 0.0);
  EXPECT_EQ(g.at(0, 0), CellState::Occupied);  // A
  EXPECT_EQ(g.at(1, 0), CellState::Free);      // B
  EXPECT_EQ(g.at(2, 0), CellState::Unknown);   // only C, outside the band
  EXPECT_EQ(g.at(0, 1), CellState::Occupied);  // E
  EXPECT_EQ(g.at(1, 1), CellState::Unknown);   // nothing observed
  EXPECT_EQ(g.at(2, 1), CellState::Free);      // D

  OctoMapProjection high;
  high.zmin = 2.0;
  high.zmax = 3.0;
  const OccupancyGrid h = readOctoMap(file, high);
  EXPECT_EQ(h.at(2, 0), CellState::Occupied);
  EXPECT_EQ(h.count(CellState::Unknown), 5u);

  OctoMapProjection all;  // no band: every voxel counts, so C makes (2, 0) occupied
  const OccupancyGrid a = readOctoMap(file, all);
  EXPECT_EQ(a.at(2, 0), CellState::Occupied);
  EXPECT_EQ(a.at(1, 0), CellState::Free);
}

TEST(OctoMapProjection, UnknownAsFreeAndInflation) {
  TempDir dir;
  const std::string file = handBuiltTree(dir);
  OctoMapProjection p;
  p.zmin = 0.0;
  p.zmax = 1.0;
  p.unknownAsFree = true;
  const OccupancyGrid f = readOctoMap(file, p);
  EXPECT_EQ(f.at(2, 0), CellState::Free);
  EXPECT_EQ(f.at(1, 1), CellState::Free);
  EXPECT_EQ(f.count(CellState::Unknown), 0u);

  p.unknownAsFree = false;
  p.inflateRadius = 0.5;  // one cell: the 4-neighbours of A and E
  const OccupancyGrid i = readOctoMap(file, p);
  EXPECT_EQ(i.at(1, 0), CellState::Occupied);
  EXPECT_EQ(i.at(1, 1), CellState::Occupied);
  EXPECT_EQ(i.at(2, 0), CellState::Unknown);
  EXPECT_EQ(i.at(2, 1), CellState::Free);
}

TEST(OctoMapProjection, RandomWorldRoundTripsThroughBt) {
  TempDir dir;
  Rng rng(11);
  const RandomWorld w = generateRandomWorld(complexWorld(), rng);
  writeOctoMap(w.grid, dir.file("w.bt"));
  EXPECT_EQ(readOctoMap(dir.file("w.bt")), w.grid);
  OctoMapProjection band;
  band.zmin = 0.2;
  band.zmax = 0.8;
  EXPECT_EQ(readOctoMap(dir.file("w.bt"), band), w.grid);
  OccupancyGrid changed = w.grid;
  changed.set(w.start, CellState::Occupied);
  writeOctoMap(changed, dir.file("c.bt"));
  EXPECT_NE(readOctoMap(dir.file("c.bt")), w.grid);
}

TEST(OctoMapProjection, ExtensionsAreReadInAnyCase) {
  TempDir dir;
  const std::string bt = handBuiltTree(dir);
  const OccupancyGrid want = readOctoMap(bt);
  std::filesystem::copy_file(bt, dir.file("upper.BT"));
  EXPECT_EQ(readOctoMap(dir.file("upper.BT")), want);
  EXPECT_EQ(loadMap(dir.file("upper.BT")).grid, want);
  octomap::OcTree tree(0.5);
  ASSERT_TRUE(tree.readBinary(bt));
  ASSERT_TRUE(tree.write(dir.file("mixed.Ot")));
  EXPECT_EQ(readOctoMap(dir.file("mixed.Ot")), want);
}

TEST(OctoMapProjection, RealScanGeb079) {
  const std::string file = findGeb079();
  OctoMapProjection band;
  band.zmin = 0.2;
  band.zmax = 1.5;
  const OccupancyGrid g = readOctoMap(file, band);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.08);
  EXPECT_EQ(g.width(), 487);
  EXPECT_EQ(g.height(), 187);
  EXPECT_GT(g.count(CellState::Free), 30000u);
  EXPECT_GT(g.count(CellState::Occupied), 10000u);
}

TEST(OctoMapProjection, BadInputIsNamed) {
  TempDir dir;
  const auto expectError = [](const std::string& file, const std::string& part) {
    expectErrorNaming<MapError>([&] { readOctoMap(file); }, {file, part});
  };
  expectError(dir.write("text.bt", "hello world\n"), "not an OctoMap binary tree");
  expectError(dir.file("missing.bt"), "cannot open");
  // A valid tree cut in half.
  const std::string whole = handBuiltTree(dir);
  std::ifstream in(whole, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  expectError(dir.write("cut.bt", bytes.substr(0, bytes.size() - 6)), "truncated");
  // A tree file that holds a counting tree, which is not an occupancy tree.
  octomap::CountingOcTree counting(0.5);
  counting.updateNode(octomap::point3d(0.1f, 0.1f, 0.1f));
  ASSERT_TRUE(counting.write(dir.file("count.ot")));
  expectError(dir.file("count.ot"), "not an occupancy tree");
  expectError(dir.write("text.ot", "# Octomap OcTree file\nid OcTree\nsize 1\nres 0.1\ndata\n"),
              "no tree data");
  OctoMapProjection bad;
  bad.zmin = 1.0;
  bad.zmax = 0.0;
  EXPECT_THROW(readOctoMap(whole, bad), InvalidArgument);
}

TEST(OctoMapProjection, TheFloorIsTheLowestMostlyOccupiedLayerAndMayBeThick) {
  // Resolution 0.1 from z = 0; a footprint of 100 cells. Layer 0: 80 cells occupied, 10 free (the floor);
  // layer 1: 60 occupied, 20 free (still floor: a thick floor); layer 2: 10 occupied, 90 free (walls).
  std::vector<LeafSlab> leaves;
  for (int i = 0; i < 80; ++i) leaves.push_back({0.0, 0.1, true});
  for (int i = 0; i < 10; ++i) leaves.push_back({0.0, 0.1, false});
  for (int i = 0; i < 60; ++i) leaves.push_back({0.1, 0.1, true});
  for (int i = 0; i < 20; ++i) leaves.push_back({0.1, 0.1, false});
  for (int i = 0; i < 10; ++i) leaves.push_back({0.2, 0.1, true});
  for (int i = 0; i < 90; ++i) leaves.push_back({0.2, 0.1, false});
  EXPECT_NEAR(detectFloorTop(leaves, 0.1, 0.0, 0.3, 100), 0.2, 1e-12);
  // One leaf of side 0.2 counts 4 cells in each of its 2 layers: alone it is the floor of a 40-cell map.
  EXPECT_NEAR(detectFloorTop({{-0.2, 0.2, true}}, 0.1, -0.2, 0.0, 40), 0.0, 1e-12);
  // ... but covers less than 5 % of a 100-cell footprint: no floor.
  EXPECT_TRUE(std::isnan(detectFloorTop({{-0.2, 0.2, true}}, 0.1, -0.2, 0.0, 100)));
  // Obstacle columns on free space (20 % of every layer occupied) have no floor.
  std::vector<LeafSlab> columns;
  for (int z = 0; z < 5; ++z)
    for (int i = 0; i < 100; ++i) columns.push_back({0.1 * z, 0.1, i < 20});
  EXPECT_TRUE(std::isnan(detectFloorTop(columns, 0.1, 0.0, 0.5, 100)));
  EXPECT_TRUE(std::isnan(detectFloorTop({}, 0.1, 0.0, 0.5, 100)));
}

TEST(OctoMapProjection, DetectedFloorBandOnGeb079AndNoneOnGeneratedColumns) {
  // geb079's floor is the voxel layer just below z = 0: the band becomes [0, robotHeight).
  OctoMapProjection p;
  p.detectFloor = true;
  p.robotHeight = 1.0;
  ZBandUsed used;
  const OccupancyGrid g = readOctoMap(findGeb079(), p, &used);
  EXPECT_TRUE(used.floorDetected);
  EXPECT_NEAR(used.floorTop, 0.0, 1e-6);
  EXPECT_NEAR(used.zmin, 0.0, 1e-6);
  EXPECT_NEAR(used.zmax, 1.0, 1e-6);
  OctoMapProjection fixed;
  fixed.zmin = used.zmin;
  fixed.zmax = used.zmax;
  EXPECT_EQ(g, readOctoMap(findGeb079(), fixed));
  EXPECT_EQ(used.free, g.count(CellState::Free));
  EXPECT_EQ(used.known, g.count(CellState::Free) + g.count(CellState::Occupied));
  // Without a floor (the project's own .bt maps: obstacle columns), the whole height, as without detection.
  TempDir dir;
  Rng rng(11);
  const RandomWorld w = generateRandomWorld(complexWorld(), rng);
  writeOctoMap(w.grid, dir.file("w.bt"));
  EXPECT_EQ(readOctoMap(dir.file("w.bt"), p, &used), w.grid);
  EXPECT_FALSE(used.floorDetected);
  EXPECT_TRUE(std::isinf(used.zmin) && std::isinf(used.zmax));
  // A given band is kept: detection only fills in a missing one.
  OctoMapProjection given = p;
  given.zmin = 0.2;
  given.zmax = 1.5;
  readOctoMap(findGeb079(), given, &used);
  EXPECT_FALSE(used.floorDetected);
  EXPECT_DOUBLE_EQ(used.zmin, 0.2);
  given.robotHeight = 0.0;
  EXPECT_THROW(readOctoMap(findGeb079(), given), InvalidArgument);
}
