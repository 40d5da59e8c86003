#include <cairo.h>
#include <gtest/gtest.h>

#include <fstream>

#include "../ExpectError.h"
#include "TempDir.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/Image.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/MovingAI.h"
#include "ompl_dqn/maps/OmplGridText.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/maps/RosMap.h"

using namespace ompl_dqn::maps;

namespace {

template <typename F>
void expectError(F&& f, const std::vector<std::string>& parts) {
  expectErrorNaming<MapError>(f, parts);
}

OccupancyGrid mixedGrid() {
  OccupancyGrid g(6, 4, 0.05, {-1.5, 2.25});
  g.set(0, 0, CellState::Occupied);
  g.set(5, 3, CellState::Occupied);
  g.set(2, 1, CellState::Unknown);
  g.set(3, 2, CellState::Occupied);
  return g;
}

}  // namespace

TEST(RosMap, RoundTripKeepsEveryCellResolutionAndOrigin) {
  TempDir dir;
  const OccupancyGrid g = mixedGrid();
  writeRosMap(g, dir.file("m.yaml"));
  const OccupancyGrid back = readRosMap(dir.file("m.yaml"));
  EXPECT_EQ(back, g);
  OccupancyGrid changed = g;
  changed.set(1, 1, CellState::Occupied);
  EXPECT_NE(back, changed);
}

TEST(RosMap, ImageRowZeroIsTheTopOfTheMap) {
  TempDir dir;
  // 2 x 2 P2: top-left black (occupied), the rest white.
  dir.write("a.pgm", "P2\n2 2\n255\n0 255\n255 255\n");
  dir.write("a.yaml", "image: a.pgm\nresolution: 0.5\norigin: [0.0, 0.0, 0.0]\n");
  const OccupancyGrid g = readRosMap(dir.file("a.yaml"));
  EXPECT_EQ(g.at(0, 1), CellState::Occupied);
  EXPECT_EQ(g.at(0, 0), CellState::Free);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.5);
}

TEST(RosMap, NegateIsZeroOneOrABoolean) {
  TempDir dir;
  // 2 x 1 P2: left black, right white; negated, black is free.
  dir.write("a.pgm", "P2\n2 1\n255\n0 255\n");
  for (const auto& [value, negated] : std::vector<std::pair<std::string, bool>>{
           {"0", false}, {"1", true}, {"false", false}, {"true", true}, {"True", true}}) {
    const OccupancyGrid g = readRosMap(
        dir.write("n.yaml", "image: a.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: " + value + "\n"));
    EXPECT_EQ(g.at(0, 0), negated ? CellState::Free : CellState::Occupied) << value;
    EXPECT_EQ(g.at(1, 0), negated ? CellState::Occupied : CellState::Free) << value;
  }
  for (const char* bad : {"2", "maybe", "[1]"})
    expectError(
        [&] {
          readRosMap(dir.write(
              "n.yaml",
              std::string("image: a.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: ") + bad + "\n"));
        },
        {"n.yaml:4", "'negate' must be 0, 1, true or false"});
}

TEST(RosMap, BadInputIsNamed) {
  TempDir dir;
  dir.write("a.pgm", "P2\n1 1\n255\n0\n");
  expectError(
      [&] { readRosMap(dir.write("m.yaml", "image: nope.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n")); },
      {"m.yaml", "nope.pgm", "does not exist"});
  expectError([&] { readRosMap(dir.write("m.yaml", "image: a.pgm\norigin: [0, 0, 0]\n")); },
              {"m.yaml", "resolution"});
  expectError([&] { readRosMap(dir.write("m.yaml", "image: a.pgm\nresolution: abc\norigin: [0, 0, 0]\n")); },
              {"m.yaml:2", "resolution"});
  expectError([&] { readRosMap(dir.write("m.yaml", "image: a.pgm\nresolution: 0.1\norigin: [0, 0]\n")); },
              {"m.yaml", "origin"});
  expectError([&] { readRosMap(dir.write("m.yaml", "image: [a.pgm\n")); }, {"m.yaml", "YAML"});
  expectError([&] { readRosMap(dir.file("missing.yaml")); }, {"missing.yaml", "cannot open"});
}

TEST(Image, NetpbmAndPngVariantsDecodeAlike) {
  TempDir dir;
  // 3 x 2: top row free, dark, free; bottom row dark, free, mid grey 127 (an obstacle: not > 127).
  dir.write("a.pgm", "P2\n# comment\n3 2\n255\n255 0 200\n10 255 127\n");
  dir.write("b.pgm", std::string("P5\n3 2\n255\n") + std::string("\xff\x00\xc8\x0a\xff\x7f", 6));
  dir.write("c.ppm", "P3\n3 2\n255\n255 255 255  0 0 0  200 200 200\n10 10 10  255 255 255  255 127 255\n");
  for (const char* f : {"a.pgm", "b.pgm", "c.ppm"}) {
    const OccupancyGrid g = readImageMap(dir.file(f));
    ASSERT_EQ(g.width(), 3) << f;
    EXPECT_TRUE(g.isFree(0, 1)) << f;
    EXPECT_FALSE(g.isFree(1, 1)) << f;
    EXPECT_TRUE(g.isFree(2, 1)) << f;
    EXPECT_FALSE(g.isFree(0, 0)) << f;
    EXPECT_TRUE(g.isFree(1, 0)) << f;
    EXPECT_FALSE(g.isFree(2, 0)) << f;
  }
  // PNG through cairo: the same 3 x 2 picture.
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 3, 2);
  unsigned char* d = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  const std::uint32_t px[2][3] = {{0xffffff, 0x000000, 0xc8c8c8}, {0x0a0a0a, 0xffffff, 0xff7fff}};
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) *reinterpret_cast<std::uint32_t*>(d + r * stride + 4 * c) = px[r][c];
  cairo_surface_mark_dirty(s);
  cairo_surface_write_to_png(s, dir.file("d.png").c_str());
  cairo_surface_destroy(s);
  EXPECT_EQ(readImageMap(dir.file("d.png")), readImageMap(dir.file("a.pgm")));
}

TEST(Image, BadInputIsNamedWithItsOffset) {
  TempDir dir;
  expectError([&] { readImage(dir.write("t.pgm", std::string("P5\n4 4\n255\n") + "\x01\x02")); },
              {"t.pgm", "truncated", "16 bytes"});
  expectError([&] { readImage(dir.write("m.pgm", "Q5\n1 1\n255\n\x01")); }, {"m.pgm", "byte 0", "magic"});
  expectError([&] { readImage(dir.write("n.pgm", "P2\n2 x\n255\n")); }, {"n.pgm", "byte 5", "height"});
  expectError([&] { readImage(dir.write("s.pgm", "P2\n2 2\n255\n1 2 3\n")); }, {"s.pgm", "truncated"});
  expectError([&] { readImage(dir.write("v.pgm", "P2\n1 1\n15\n16\n")); }, {"v.pgm", "pixel value"});
  expectError([&] { readImage(dir.write("p.png", "\x89PNG\r\n\x1a\n garbage")); }, {"p.png", "PNG"});
}

TEST(MovingAI, MapAndScenariosAgreeWithDijkstra) {
  TempDir dir;
  dir.write("t.map",
            "type octile\nheight 3\nwidth 6\nmap\n"
            "......\n"
            "@@@@.T\n"
            "......\n");
  // Lengths worked out by hand (see GridSearchTest.WallWithGap): 10 round the wall; 4 straight along the top.
  dir.write("t.scen",
            "version 1\n"
            "0\tt.map\t6\t3\t0\t0\t0\t2\t10\n"
            "0\tt.map\t6\t3\t0\t0\t4\t0\t4\n");
  const OccupancyGrid g = readMovingAIMap(dir.file("t.map"));
  EXPECT_EQ(g.width(), 6);
  EXPECT_EQ(g.height(), 3);
  EXPECT_FALSE(g.isFree(0, 1));
  EXPECT_TRUE(g.isFree(4, 1));
  EXPECT_FALSE(g.isFree(5, 1));  // tree
  const auto sc = readMovingAIScenarios(dir.file("t.scen"));
  ASSERT_EQ(sc.size(), 2u);
  EXPECT_EQ(sc[0].start, (Cell{0, 2}));  // file row 0 is the top: y = 2
  EXPECT_EQ(sc[0].goal, (Cell{0, 0}));
  for (const Scenario& s : sc) EXPECT_NEAR(dijkstra(g, s.start, s.goal).length, s.optimalLength, 1e-9);
}

TEST(MovingAI, ScenariosKnowTheirLineWithoutAHeaderAndAfterBlankLines) {
  TempDir dir;
  const auto sc = readMovingAIScenarios(
      dir.write("n.scen", "0\tt.map\t6\t3\t0\t0\t0\t2\t10\n\n\r\n0\tt.map\t6\t3\t0\t0\t4\t0\t4\n"));
  ASSERT_EQ(sc.size(), 2u);
  EXPECT_EQ(sc[0].line, 1u);
  EXPECT_EQ(sc[1].line, 4u);
  const auto versioned =
      readMovingAIScenarios(dir.write("v.scen", "version 1\n\n0\tt.map\t6\t3\t0\t0\t4\t0\t4\n"));
  EXPECT_EQ(versioned.at(0).line, 3u);
}

TEST(MovingAI, BadInputIsNamedWithItsLine) {
  TempDir dir;
  expectError([&] { readMovingAIMap(dir.write("a.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n")); },
              {"a.map:6", "2 cells", "3"});
  expectError([&] { readMovingAIMap(dir.write("b.map", "type octile\nheight 3\nwidth 3\nmap\n...\n...\n")); },
              {"b.map", "3 rows", "has 2"});
  expectError([&] { readMovingAIMap(dir.write("c.map", "type octile\nheight x\nwidth 3\nmap\n")); },
              {"c.map:2", "height", "'x'"});
  expectError([&] { readMovingAIMap(dir.write("d.map", "type octile\nheight 1\nwidth 3\nmap\n.?.\n")); },
              {"d.map:5", "terrain"});
  expectError([&] { readMovingAIScenarios(dir.write("e.scen", "version 1\n0\tm\t6\t3\t0\t0\t9\t2\t10\n")); },
              {"e.scen:2", "outside"});
  expectError([&] { readMovingAIScenarios(dir.write("f.scen", "version 1\n0\tm\t6\t3\t0\n")); },
              {"f.scen:2", "9 fields"});
}

TEST(OmplGridText, ReadsOmplsXMajorLayout) {
  TempDir dir;
  dir.write("env.txt",
            "discretization(cells): 3 2\nstart(cells): 0 0\nend(cells): 2 1\nenvironment:\n"
            "0 1\n"    // x = 0: (0,0) free, (0,1) obstacle
            "0 0\n"    // x = 1
            "1 0\n");  // x = 2: (2,0) obstacle
  const GridProblem p = readOmplGridText(dir.file("env.txt"));
  EXPECT_EQ(p.grid.width(), 3);
  EXPECT_EQ(p.grid.height(), 2);
  EXPECT_FALSE(p.grid.isFree(0, 1));
  EXPECT_FALSE(p.grid.isFree(2, 0));
  EXPECT_TRUE(p.grid.isFree(1, 1));
  EXPECT_EQ(p.start, (Cell{0, 0}));
  EXPECT_EQ(p.goal, (Cell{2, 1}));
  // Both diagonals are corner cuts here, so the path goes (0,0) -> (1,0) -> (1,1) -> (2,1).
  EXPECT_NEAR(dijkstra(p.grid, p.start, p.goal).length, 3.0, 1e-12);
}

TEST(OmplGridText, BadInputIsNamedWithItsLine) {
  TempDir dir;
  const std::string head = "discretization(cells): 2 2\nstart(cells): 0 0\nend(cells): 1 1\nenvironment:\n";
  expectError([&] { readOmplGridText(dir.write("a.txt", head + "0 0\n0\n")); },
              {"a.txt", "4 cells", "has 3"});
  expectError([&] { readOmplGridText(dir.write("b.txt", head + "0 x\n0 0\n")); }, {"b.txt:5", "'x'"});
  expectError([&] { readOmplGridText(dir.write("c.txt", "discretization(cells): 2 q\n")); },
              {"c.txt:1", "height"});
  expectError([&] { readOmplGridText(dir.write("d.txt", "hello\n")); },
              {"d.txt:1", "not an OMPL grid text file", "'hello'"});
  expectError([&] { readOmplGridText(dir.write("e.txt", head + "0 0\n0 0\n0\n")); },
              {"e.txt:7", "more values"});
}

TEST(CellFrame, MovingAIAndImagesCountRowsFromTheTopAsTheirFilesDo) {
  TempDir dir;
  dir.write("t.map", "type octile\nheight 3\nwidth 2\nmap\n@.\n..\n..\n");
  const LoadedMap m = loadMap(dir.file("t.map"));
  EXPECT_EQ(m.cells.convention, CellConvention::RowsFromTop);
  // File cell (0, 0) is the obstacle in the top row: grid row 2.
  EXPECT_EQ(m.cells.toGrid({0, 0}), (Cell{0, 2}));
  EXPECT_EQ(m.grid.at(m.cells.toGrid({0, 0})), CellState::Occupied);
  EXPECT_EQ(m.cells.toFile({1, 0}), (Cell{1, 2}));
  EXPECT_EQ(m.cells.toFile(m.cells.toGrid({1, 1})), (Cell{1, 1}));
  // A scenario's cells, read by the .scen reader into grid cells, print back as the file wrote them.
  dir.write("t.scen", "version 1\n0\tt.map\t2\t3\t1\t0\t0\t2\t2\n");
  const Scenario sc = readMovingAIScenarios(dir.file("t.scen")).at(0);
  EXPECT_EQ(m.cells.toFile(sc.start), (Cell{1, 0}));
  EXPECT_EQ(m.cells.toFile(sc.goal), (Cell{0, 2}));
  dir.write("t.pgm", "P2 1 2 255 0 255\n");  // the top pixel black
  const LoadedMap image = loadMap(dir.file("t.pgm"));
  EXPECT_EQ(image.cells.convention, CellConvention::RowsFromTop);
  EXPECT_EQ(image.grid.at(image.cells.toGrid({0, 0})), CellState::Occupied);
  // The grid's own numbering elsewhere: ROS map_server's map frame is y-up.
  writeRosMap(mixedGrid(), dir.file("m.yaml"));
  const LoadedMap ros = loadMap(dir.file("m.yaml"));
  EXPECT_EQ(ros.cells.convention, CellConvention::GridRows);
  EXPECT_EQ(ros.cells.toGrid({2, 1}), (Cell{2, 1}));
}

TEST(MapFile, DispatchesOnExtensionAndRejectsUnknownOnes) {
  TempDir dir;
  const OccupancyGrid g = mixedGrid();
  writeRosMap(g, dir.file("m.yaml"));
  EXPECT_EQ(loadMap(dir.file("m.yaml")).grid, g);
  OctoMapProjection unknownFree;
  unknownFree.unknownAsFree = true;
  EXPECT_EQ(loadMap(dir.file("m.yaml"), unknownFree).grid.count(CellState::Unknown), 0u);
  EXPECT_THROW(loadMap(dir.write("x.foo", "")), InvalidArgument);
}

TEST(Render, WritesAPng) {
  TempDir dir;
  Rng rng(1);
  const RandomWorld w = generateRandomWorld(complexWorld(), rng);
  RenderOptions o;
  o.start = w.start;
  o.goal = w.goal;
  o.title = "test";
  o.paths.push_back({{w.grid.cellCenter(w.start), w.grid.cellCenter(w.goal)}, {1, 0, 0}, "line"});
  renderPng(w.grid, dir.file("w.png"), o);
  const Image img = readImage(dir.file("w.png"));
  EXPECT_GT(img.width, 20 * 30);
}
