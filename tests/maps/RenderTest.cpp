// Map pictures: where the layout puts the map, the legend, the ticks and every text, and that paths drawn on
// the same cells all stay visible.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "TempDir.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/Image.h"
#include "ompl_dqn/maps/Render.h"

using namespace ompl_dqn::maps;

namespace {

// geb079 as the OctoMap projection reads it: 487 x 187 cells of 0.08 m from (-8, -7.52) m.
OccupancyGrid gebLike() {
  OccupancyGrid g(487, 187, 0.08, {-8.0, -7.52});
  for (int x = 0; x < g.width(); ++x) g.set(x, 0, CellState::Occupied), g.set(x, 1, CellState::Unknown);
  return g;
}

RenderOptions withPathsAndLegend(const OccupancyGrid& g) {
  RenderOptions o;
  o.title = "a title";
  o.start = Cell{3, 5};
  o.goal = Cell{g.width() - 4, g.height() - 5};
  const std::vector<WorldPoint> line{g.cellCenter(*o.start), g.cellCenter(*o.goal)};
  o.paths = {{line, {1, 0, 0}, "dqn"},
             {line, {0, 0, 1}, "dqn_fallback"},
             {line, {0, 0.6, 0}, "a planner with a long name, longer than the legend would be otherwise"}};
  return o;
}

const AxisTick& tickOf(const std::vector<AxisTick>& ticks, double value) {
  const auto it =
      std::find_if(ticks.begin(), ticks.end(), [&](const AxisTick& t) { return t.value == value; });
  EXPECT_NE(it, ticks.end()) << "no tick at " << value;
  return it == ticks.end() ? ticks.front() : *it;
}

void expectEverythingOnThePageAndOffTheMap(const MapFigureLayout& L) {
  EXPECT_EQ(L.page.x, 0.0);
  EXPECT_EQ(L.page.y, 0.0);
  EXPECT_TRUE(L.page.contains(L.map));
  EXPECT_TRUE(L.page.contains(L.legend));
  EXPECT_FALSE(L.map.intersects(L.legend));
  for (const FigureText& t : L.texts) {
    EXPECT_TRUE(L.page.contains(t.box)) << "'" << t.text << "' leaves the page";
    EXPECT_FALSE(L.map.intersects(t.box)) << "'" << t.text << "' covers the map";
    EXPECT_GT(t.box.width, 0.0) << t.text;
  }
  for (const LegendEntry& e : L.entries) EXPECT_TRUE(L.legend.contains(e.sample));
}

}  // namespace

TEST(Render, ARealMapHasMetreAxesCellAxesAndItsLegendBelowOutsideTheMap) {
  const OccupancyGrid g = gebLike();
  const RenderOptions o = withPathsAndLegend(g);
  const MapFigureLayout L = layoutMapFigure(g, o);
  EXPECT_TRUE(L.metres);
  EXPECT_EQ(L.cellPixels, 2);  // 1200 / 487
  EXPECT_EQ(L.map.width, 974.0);
  EXPECT_EQ(L.map.height, 374.0);
  EXPECT_FALSE(L.legendBeside);  // a wide map: below
  EXPECT_GE(L.legend.y, L.map.bottom());
  expectEverythingOnThePageAndOffTheMap(L);
  EXPECT_FALSE(L.top.empty());
  EXPECT_FALSE(L.right.empty());
  // The legend names the paths, the start and goal in cells and metres, the cell states and the scale.
  const auto hasText = [&](const std::string& s) {
    return std::any_of(L.texts.begin(), L.texts.end(), [&](const FigureText& t) { return t.text == s; });
  };
  EXPECT_TRUE(hasText("dqn_fallback"));
  EXPECT_TRUE(hasText("start (3, 5) = (-7.72, -7.08) m"));
  EXPECT_TRUE(hasText("unknown (never observed)"));
  EXPECT_TRUE(hasText("x (m)"));
  EXPECT_TRUE(hasText("cell y (row, up)"));
  // The scale bar: the longest 1, 2 or 5 x 10^k m within a third of the map (324.7 px, at most 200): 5 m
  // is 62.5 cells, 125 px; 10 m would be 250 px.
  EXPECT_EQ(L.scaleBarMetres, 5.0);
  const auto bar = std::find_if(L.entries.begin(), L.entries.end(),
                                [](const LegendEntry& e) { return e.kind == LegendEntry::Kind::ScaleBar; });
  ASSERT_NE(bar, L.entries.end());
  EXPECT_DOUBLE_EQ(bar->sample.width, 125.0);
}

TEST(Render, MetreTicksSitAtTheirMetresInTheMapsFrameYUp) {
  // 40 x 20 cells of 0.5 m from (-2, 1) m: x spans [-2, 18) m, y [1, 11) m; 10 pixels a cell.
  OccupancyGrid g(40, 20, 0.5, {-2.0, 1.0});
  RenderOptions o;
  o.cellPixels = 10;
  const MapFigureLayout L = layoutMapFigure(g, o);
  ASSERT_TRUE(L.metres);
  EXPECT_DOUBLE_EQ(tickOf(L.bottom, 0.0).pixel, L.map.x + 40);    // 2 m = 4 cells right of the left edge
  EXPECT_DOUBLE_EQ(tickOf(L.bottom, 10.0).pixel, L.map.x + 240);  // 12 m = 24 cells
  EXPECT_DOUBLE_EQ(tickOf(L.bottom, -2.0).pixel, L.map.x);
  EXPECT_EQ(tickOf(L.bottom, 10.0).label, "10");
  EXPECT_DOUBLE_EQ(tickOf(L.left, 1.0).pixel, L.map.bottom());       // y up: the origin is at the bottom
  EXPECT_DOUBLE_EQ(tickOf(L.left, 5.0).pixel, L.map.bottom() - 80);  // 4 m = 8 cells up
  EXPECT_DOUBLE_EQ(tickOf(L.left, 11.0).pixel, L.map.y);             // the top edge
  // Cell indices above and right, each at its cell's centre.
  EXPECT_DOUBLE_EQ(tickOf(L.top, 0.0).pixel, L.map.x + 5);
  EXPECT_DOUBLE_EQ(tickOf(L.right, 0.0).pixel, L.map.bottom() - 5);
  EXPECT_EQ(tickOf(L.top, 0.0).label, "0");
  // Steps: 1, 2 or 5 x 10^k, the smallest whose labels keep apart; ticks evenly spaced.
  for (const auto* ticks : {&L.bottom, &L.left, &L.top, &L.right}) {
    ASSERT_GE(ticks->size(), 3u);
    const double step = (*ticks)[1].value - (*ticks)[0].value;
    for (std::size_t i = 1; i < ticks->size(); ++i)
      EXPECT_NEAR((*ticks)[i].value - (*ticks)[i - 1].value, step, 1e-9);
  }
  EXPECT_DOUBLE_EQ(L.bottom[1].value - L.bottom[0].value, 2.0);  // 1 m (20 px) is too tight for "-2".."18"
  expectEverythingOnThePageAndOffTheMap(L);
  // Labels of the bottom axis do not overlap one another.
  std::vector<PixelRect> bottomLabels;
  for (const AxisTick& t : L.bottom)
    for (const FigureText& f : L.texts)
      if (f.text == t.label && f.box.y > L.map.bottom()) bottomLabels.push_back(f.box);
  ASSERT_EQ(bottomLabels.size(), L.bottom.size());
  for (std::size_t i = 1; i < bottomLabels.size(); ++i)
    EXPECT_FALSE(bottomLabels[i - 1].intersects(bottomLabels[i]));
}

TEST(Render, APaperWorldHasCellAxesAndItsLegendBeside) {
  OccupancyGrid g(20, 20);
  g.set(5, 5, CellState::Occupied);
  const RenderOptions o = withPathsAndLegend(g);
  const MapFigureLayout L = layoutMapFigure(g, o);
  EXPECT_FALSE(L.metres);
  EXPECT_EQ(L.cellPixels, 40);
  EXPECT_TRUE(L.legendBeside);
  EXPECT_GE(L.legend.x, L.map.right());
  EXPECT_TRUE(L.top.empty());
  EXPECT_TRUE(L.right.empty());
  EXPECT_EQ(L.scaleBarMetres, 0.0);
  EXPECT_DOUBLE_EQ(tickOf(L.bottom, 0.0).pixel, L.map.x + 20);
  EXPECT_DOUBLE_EQ(tickOf(L.bottom, 19.0).pixel, L.map.x + 780);
  EXPECT_DOUBLE_EQ(tickOf(L.left, 19.0).pixel, L.map.y + 20);  // row 19 is the top row
  EXPECT_EQ(L.bottom.size(), 20u);                             // 40 px a cell: every cell labelled
  expectEverythingOnThePageAndOffTheMap(L);
}

TEST(Render, CellAxesOfAFileThatCountsRowsFromTheTopCountThemSo) {
  OccupancyGrid g(20, 20);  // a MovingAI map or an image: row 0 of the file is the top row
  RenderOptions o = withPathsAndLegend(g);
  o.cells = CellConvention::RowsFromTop;
  const MapFigureLayout L = layoutMapFigure(g, o);
  EXPECT_DOUBLE_EQ(tickOf(L.left, 0.0).pixel, L.map.y + 20);    // row 0 is the top row
  EXPECT_DOUBLE_EQ(tickOf(L.left, 19.0).pixel, L.map.y + 780);  // row 19 the bottom one
  EXPECT_DOUBLE_EQ(tickOf(L.bottom, 3.0).pixel, L.map.x + 140);  // columns as ever
  // The legend names the start, grid cell (3, 5), as the file does: (3, 20 - 1 - 5).
  const auto start = std::find_if(L.texts.begin(), L.texts.end(),
                                  [](const FigureText& t) { return t.text.rfind("start ", 0) == 0; });
  ASSERT_NE(start, L.texts.end());
  EXPECT_EQ(start->text, "start (3, 14)");
  expectEverythingOnThePageAndOffTheMap(L);
}

TEST(Render, ALongTitleWidensThePage) {
  OccupancyGrid g(10, 10);
  RenderOptions o;
  o.cellPixels = 4;
  o.title = std::string(200, 'W');
  const MapFigureLayout L = layoutMapFigure(g, o);
  const auto title =
      std::find_if(L.texts.begin(), L.texts.end(), [&](const FigureText& t) { return t.text == o.title; });
  ASSERT_NE(title, L.texts.end());
  EXPECT_GT(title->box.width, 1000.0);
  EXPECT_TRUE(L.page.contains(title->box));
}

TEST(Render, PathsOnTheSameCellsAreDrawnSideBySideAndAllStayVisible) {
  OccupancyGrid g(20, 20);
  RenderOptions o;
  o.cellPixels = 20;
  o.gridLines = false;
  // The same path twice (dqn identical to dqn_fallback), along a row and then a diagonal.
  const std::vector<WorldPoint> path{g.cellCenter({2, 10}), g.cellCenter({12, 10}), g.cellCenter({17, 15})};
  o.paths = {{path, {1, 0, 0}, "dqn"}, {path, {0, 0, 1}, "dqn_fallback"}};
  const MapFigureLayout L = layoutMapFigure(g, o);
  ASSERT_EQ(L.paths.size(), 2u);
  EXPECT_GT(L.paths[0].width, L.paths[1].width);  // the first widest, under the later ones
  EXPECT_DOUBLE_EQ(L.paths[1].offset - L.paths[0].offset, 0.9 * 5.0);  // 0.9 of the base width cp / 4
  EXPECT_DOUBLE_EQ(L.paths[0].offset, -L.paths[1].offset);             // centred on the path

  TempDir dir;
  renderPng(g, dir.file("p.png"), o);
  const Image img = readImage(dir.file("p.png"));
  ASSERT_EQ(img.channels, 3);
  ASSERT_EQ(img.width, static_cast<int>(L.page.width));
  std::size_t red = 0, blue = 0;
  for (int y = static_cast<int>(L.map.y); y < static_cast<int>(L.map.bottom()); ++y)
    for (int x = static_cast<int>(L.map.x); x < static_cast<int>(L.map.right()); ++x) {
      const std::uint8_t* p = &img.pixels[3 * (static_cast<std::size_t>(y) * img.width + x)];
      red += p[0] == 255 && p[1] == 0 && p[2] == 0;
      blue += p[0] == 0 && p[1] == 0 && p[2] == 255;
    }
  // The path is 200 + 100 * sqrt(2) = 341 px long. The blue line (5 px wide, drawn last) is whole; the red
  // one (8 px wide, 4.5 px to the other side) shows at least 4 full rows of pixels beside it.
  EXPECT_GT(blue, 4u * 300);
  EXPECT_GT(red, 4u * 300);
}

TEST(Render, AnEmptyGridOrAPictureTooLargeIsRefusedNamingTheFile) {
  TempDir dir;
  try {
    renderPng(OccupancyGrid(), dir.file("e.png"));
    FAIL() << "no error";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("e.png: cannot render an empty grid"), std::string::npos)
        << e.what();
  }
  RenderOptions o;
  o.cellPixels = 40;
  EXPECT_THROW(layoutMapFigure(OccupancyGrid(1000, 1000), o), InvalidArgument);  // 1.6 gigapixels
  EXPECT_THROW(layoutMapFigure(OccupancyGrid(1000, 1), o), InvalidArgument);     // 40000 px wide
}
