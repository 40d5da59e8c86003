#include <gtest/gtest.h>
#include <octomap/CountingOcTree.h>
#include <octomap/OcTree.h>

#include <filesystem>
#include <fstream>

#include "../ExpectError.h"
#include "TempDir.h"
#include "ompl_dqn/maps/Errors.h"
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
