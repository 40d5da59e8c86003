// Small hostile files from the probe of issue 10: each is refused in one line naming the file and the true
// reason, before anything large is allocated.

#include <gtest/gtest.h>

#include <filesystem>
#include <random>
#include <string>

#include "../ExpectError.h"
#include "TempDir.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridLimits.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/Image.h"
#include "ompl_dqn/maps/MapFile.h"
#include "ompl_dqn/maps/MovingAI.h"
#include "ompl_dqn/maps/OctoMapProjection.h"
#include "ompl_dqn/maps/OmplGridText.h"
#include "ompl_dqn/maps/RosMap.h"

using namespace ompl_dqn::maps;

namespace {

template <typename F>
void expectOneLine(F&& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const MapError& e) {
    const std::string what = e.what();
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_LT(what.size(), 400u) << what;
  }
}

std::string u32be(std::uint32_t v) {
  return {static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8),
          static_cast<char>(v)};
}

// A PNG signature and IHDR chunk (CRC not checked here) claiming \p w x \p h, then nothing.
std::string pngHeader(std::uint32_t w, std::uint32_t h, int depth = 8, int colour = 0) {
  return std::string("\x89PNG\r\n\x1a\n", 8) + u32be(13) + "IHDR" + u32be(w) + u32be(h) +
         static_cast<char>(depth) + static_cast<char>(colour) + std::string(3, '\0') + u32be(0);
}

class GridLimitSetting : public ::testing::Test {
 protected:
  void TearDown() override { setMaxGridCells(kDefaultMaxGridCells); }
};

}  // namespace

TEST(GridLimit, OmplGridTextHeaderOf65536SquaredIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string f = dir.write(
      "big.txt",
      "discretization(cells): 65536 65536\nstart(cells): 0 0\nend(cells): 1 1\nenvironment:\n0 0\n");
  expectOneLine([&] { readOmplGridText(f); },
                {f, "65536 x 65536", "more than the limit of 16777216 cells", "--max-cells"});
}

TEST(GridLimit, OmplGridTextHeaderClaimingMoreCellsThanBytesIsRefused) {
  TempDir dir;
  const std::string f =
      dir.write("claim.txt",
                "discretization(cells): 4000 4000\nstart(cells): 0 0\nend(cells): 1 1\nenvironment:\n0 0\n");
  expectOneLine([&] { readOmplGridText(f); }, {f, "truncated", "16000000 cells"});
}

TEST(GridLimit, MovingAIHeaderIsCheckedAgainstTheLimit) {
  TempDir dir;
  const std::string f = dir.write("big.map", "type octile\nheight 8192\nwidth 8192\nmap\n..\n");
  expectOneLine([&] { readMovingAIMap(f); }, {f, "8192 x 8192", "limit"});
}

TEST(GridLimit, PngSizeIsCheckedOnItsHeaderBeforeDecoding) {
  TempDir dir;
  const std::string f = dir.write("big.png", pngHeader(30000, 30000));
  expectOneLine([&] { readImage(f); }, {f, "30000 x 30000", "limit"});
}

TEST(GridLimit, PnmSizeIsCheckedAgainstTheLimit) {
  TempDir dir;
  const std::string f = dir.write("big.pgm", "P5 65536 65536 255\n");
  expectOneLine([&] { readImage(f); }, {f, "65536 x 65536", "limit"});
}

TEST_F(GridLimitSetting, TheLimitIsRaisableAndLowerable) {
  TempDir dir;
  const std::string f = dir.write("m.map", "type octile\nheight 2\nwidth 3\nmap\n...\n...\n");
  setMaxGridCells(5);
  expectOneLine([&] { readMovingAIMap(f); }, {f, "3 x 2", "limit of 5 cells"});
  setMaxGridCells(6);
  EXPECT_EQ(readMovingAIMap(f).size(), 6u);
  EXPECT_THROW(setMaxGridCells(0), InvalidArgument);
  EXPECT_THROW(setMaxGridCells(kMaxGridCellsCeiling + 1), InvalidArgument);
}

TEST(PngErrors, CorruptPngsGiveTheTrueReasonNotOutOfMemory) {
  TempDir dir;
  const std::string cut = dir.write("cut.png", pngHeader(4, 4));
  expectOneLine([&] { readImage(cut); }, {cut, "corrupt or truncated PNG image data"});
  const std::string depth = dir.write("depth.png", pngHeader(4, 4, 3, 2));
  expectOneLine([&] { readImage(depth); }, {depth, "bit depth 3 with colour type 2"});
  const std::string chunk =
      dir.write("chunk.png", std::string("\x89PNG\r\n\x1a\n", 8) + u32be(13) + "IDAT" + std::string(17, 'x'));
  expectOneLine([&] { readImage(chunk); }, {chunk, "not a 13-byte IHDR"});
  const std::string shortHead = dir.write("short.png", std::string("\x89PNG\r\n\x1a\n", 8) + "abc");
  expectOneLine([&] { readImage(shortHead); }, {shortHead, "truncated PNG header"});
}

TEST(PhysicalRange, RosResolutionsAndOriginsOutsideTheRangeAreRefused) {
  TempDir dir;
  dir.write("m.pgm", "P2 2 2 255 254 254 254 254\n");
  const std::string huge = dir.write("huge.yaml", "image: m.pgm\nresolution: 1e308\norigin: [0, 0, 0]\n");
  expectOneLine([&] { readRosMap(huge); }, {huge, "resolution 1e+308 m is outside [0.0001, 1000] m"});
  const std::string tiny = dir.write("tiny.yaml", "image: m.pgm\nresolution: 1e-320\norigin: [0, 0, 0]\n");
  expectOneLine([&] { readRosMap(tiny); }, {tiny, "is outside [0.0001, 1000] m"});
  const std::string far = dir.write("far.yaml", "image: m.pgm\nresolution: 0.05\norigin: [2e7, 0, 0]\n");
  expectOneLine([&] { readRosMap(far); }, {far, "coordinate 2e+07 m, beyond the accepted +-1e+07 m"});
  EXPECT_EQ(readRosMap(dir.write("ok.yaml", "image: m.pgm\nresolution: 0.05\norigin: [-1e6, 3, 0]\n")).size(),
            4u);
}

TEST(PhysicalRange, OctoMapResolutionOutsideTheRangeIsRefused) {
  TempDir dir;
  const std::string f =
      dir.write("r.bt", "# Octomap OcTree binary file\nid OcTree\nsize 1\nres 1e300\ndata\n\x00\x00");
  expectOneLine([&] { readOctoMap(f); }, {f, "resolution 1e+300 m is outside"});
}

TEST(Excerpts, FileContentIsQuotedShortAndEscaped) {
  EXPECT_EQ(quoteExcerpt("ab\x1b[31mc\n"), "'ab\\x1b[31mc\\x0a'");
  EXPECT_EQ(quoteExcerpt(std::string("a\0b", 3)), "'a\\x00b'");
  EXPECT_EQ(quoteExcerpt("it's \\"), "'it\\'s \\\\'");
  EXPECT_EQ(quoteExcerpt(std::string(100, 'x'), 5), "'xxxxx'...");
  EXPECT_EQ(escapeExcerpt("it's\tx", 10), "it's\\x09x");
  TempDir dir;
  const std::string line = "\x1b]0;owned\x07" + std::string(2'000'000, 'z');
  const std::string f = dir.write("long.txt", "discretization(cells): 2 2\n" + line + "\n");
  expectOneLine([&] { readOmplGridText(f); }, {f, "unexpected line '\\x1b]0;owned\\x07zz"});
  const std::string nul = dir.write("nul.map", std::string("type octile\nheight 1\nwidth 1\nmap\n\0\n", 36));
  expectOneLine([&] { readMovingAIMap(nul); }, {nul, "unknown terrain '\\x00'"});
}

TEST(FileInputErrors, ASymlinkLoopIsNamedAsSuch) {
  TempDir dir;
  std::filesystem::create_symlink(dir.file("b.map"), dir.file("a.map"));
  std::filesystem::create_symlink(dir.file("a.map"), dir.file("b.map"));
  expectOneLine([&] { readMovingAIMap(dir.file("a.map")); }, {dir.file("a.map"), "a loop of symbolic links"});
}

TEST(FileInputErrors, MagicIsCheckedOnTheFirstBytes) {
  TempDir dir;
  const std::string f = dir.write("x.png", "GIF89a and then some");
  expectOneLine([&] { readImage(f); }, {f, "wrong magic"});
  const std::string t = dir.write("x.bt", "# Octomap OcTree file\n");
  expectOneLine([&] { readOctoMap(t); }, {t, "not an OctoMap binary tree"});
  const std::string m = dir.write("x.map", "\n\nP5 2 2 255\n");
  expectOneLine([&] { readMovingAIMap(m); }, {m + ":3", "not a MovingAI .map file"});
}

TEST(Inflation, EqualsTheDiskStampOnRandomGrids) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyGrid g(17 + trial, 23, 0.5);
    for (std::size_t i = 0; i < g.size(); ++i)
      if (rng() % 9 == 0) g.set(g.cellOf(i), CellState::Occupied);
    const double radius = 0.25 * static_cast<double>(trial % 9);
    OccupancyGrid expected = g;
    const double r = radius / g.resolution();
    for (std::size_t i = 0; i < g.size(); ++i) {
      const Cell c = g.cellOf(i);
      for (std::size_t j = 0; j < g.size(); ++j) {
        const Cell o = g.cellOf(j);
        const double dx = c.x - o.x, dy = c.y - o.y;
        if (g.at(o) == CellState::Occupied && dx * dx + dy * dy <= r * r + 1e-9)
          expected.set(c, CellState::Occupied);
      }
    }
    inflate(g, radius);
    EXPECT_EQ(g, expected) << "trial " << trial << ", radius " << radius;
  }
}

TEST(Inflation, ARadiusBeyondTheMapFillsItAndAHugeOneIsRefused) {
  OccupancyGrid g(300, 300, 0.08);
  g.set(5, 7, CellState::Occupied);
  inflate(g, 100.0);  // 1250 cells: larger than the map, in linear time
  EXPECT_EQ(g.count(CellState::Occupied), g.size());
  OctoMapProjection p;
  p.inflateRadius = 1e30;
  EXPECT_THROW(p.validate(), InvalidArgument);
  p.inflateRadius = kMaxInflateRadius;
  EXPECT_NO_THROW(p.validate());
}
