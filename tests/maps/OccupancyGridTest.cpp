#include <gtest/gtest.h>

#include <limits>

#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/OccupancyGrid.h"

using namespace ompl_dqn::maps;

TEST(OccupancyGrid, WorldCellConversionFollowsTheConvention) {
  OccupancyGrid g(4, 3, 0.5, {-1.0, 2.0});
  EXPECT_EQ(g.worldToCell({-1.0, 2.0}), (Cell{0, 0}));
  EXPECT_EQ(g.worldToCell({-0.51, 2.49}), (Cell{0, 0}));
  EXPECT_EQ(g.worldToCell({-0.5, 2.5}), (Cell{1, 1}));
  EXPECT_EQ(g.worldToCell({0.99, 3.49}), (Cell{3, 2}));
  EXPECT_FALSE(g.inBounds(g.worldToCell({1.0, 3.0})));
  EXPECT_FALSE(g.inBounds(g.worldToCell({-1.01, 2.0})));
  EXPECT_DOUBLE_EQ(g.cellCenter({3, 2}).x, 0.75);
  EXPECT_DOUBLE_EQ(g.cellCenter({3, 2}).y, 3.25);
  EXPECT_DOUBLE_EQ(g.upperCorner().x, 1.0);
  EXPECT_DOUBLE_EQ(g.upperCorner().y, 3.5);
}

TEST(OccupancyGrid, CheckedAccessAndFreeness) {
  OccupancyGrid g(3, 2);
  g.set(1, 1, CellState::Occupied);
  g.set(2, 0, CellState::Unknown);
  EXPECT_TRUE(g.isFree(0, 0));
  EXPECT_FALSE(g.isFree(1, 1));
  EXPECT_FALSE(g.isFree(2, 0));   // unknown is an obstacle
  EXPECT_FALSE(g.isFree(-1, 0));  // out of bounds is an obstacle
  EXPECT_FALSE(g.isFree(0, 2));
  EXPECT_THROW(g.at(3, 0), std::out_of_range);
  EXPECT_THROW(g.set(0, -1, CellState::Free), std::out_of_range);
  EXPECT_EQ(g.count(CellState::Free), 4u);
  EXPECT_THROW(OccupancyGrid(0, 3), InvalidArgument);
  EXPECT_THROW(OccupancyGrid(3, 3, -1.0), InvalidArgument);
}

TEST(OccupancyGrid, OneCellChangeMakesGridsUnequal) {
  OccupancyGrid a(5, 5, 0.1), b = a;
  EXPECT_EQ(a, b);
  b.set(4, 4, CellState::Occupied);
  EXPECT_NE(a, b);
  EXPECT_NE(a, OccupancyGrid(5, 5, 0.2));
}

TEST(OccupancyGrid, InflationByRadius) {
  OccupancyGrid g(7, 7, 0.5);
  g.set(3, 3, CellState::Occupied);
  inflate(g, 1.0);  // 2 cells: the disk of radius 2 around (3, 3)
  EXPECT_EQ(g.at(5, 3), CellState::Occupied);
  EXPECT_EQ(g.at(3, 1), CellState::Occupied);
  EXPECT_EQ(g.at(4, 4), CellState::Occupied);  // distance sqrt(2)
  EXPECT_EQ(g.at(5, 4), CellState::Free);      // distance sqrt(5) > 2
  EXPECT_EQ(g.at(6, 3), CellState::Free);
  EXPECT_EQ(g.count(CellState::Occupied), 13u);
}

TEST(OccupancyGrid, RefineSplitsEveryCellIntoABlockOverTheSameWorld) {
  OccupancyGrid g(3, 2, 0.1, {1.0, -2.0});
  g.set(1, 0, CellState::Occupied);
  g.set(2, 1, CellState::Unknown);
  const OccupancyGrid r = refineGrid(g, 2);
  ASSERT_EQ(r.width(), 6);
  ASSERT_EQ(r.height(), 4);
  EXPECT_DOUBLE_EQ(r.resolution(), 0.05);
  EXPECT_DOUBLE_EQ(r.origin().x, 1.0);
  EXPECT_DOUBLE_EQ(r.upperCorner().x, g.upperCorner().x);
  EXPECT_DOUBLE_EQ(r.upperCorner().y, g.upperCorner().y);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 6; ++x) EXPECT_EQ(r.at(x, y), g.at(x / 2, y / 2)) << x << "," << y;
  EXPECT_EQ(r.count(CellState::Occupied), 4u);
  EXPECT_EQ(r.count(CellState::Unknown), 4u);
  EXPECT_EQ(refineCell({2, 1}, 3), (Cell{7, 4}));
  EXPECT_EQ(refineGrid(g, 1), g);
  EXPECT_THROW(refineGrid(g, 0), InvalidArgument);
  EXPECT_THROW(refineGrid(g, kMaxRefine + 1), InvalidArgument);
}

TEST(OccupancyGrid, MetreTextNamesCellCentresAndExtentsExactly) {
  // Far from the origin, 6 significant digits named the wrong cell (1000.1 is outside a 10-cell map).
  const OccupancyGrid o1k(10, 10, 0.01, {1000.0, 2000.0});
  EXPECT_EQ(metreText(o1k, o1k.cellCenter({9, 5})), "(1000.095, 2000.055) m");
  EXPECT_EQ(o1k.worldToCell({1000.095, 2000.055}), (Cell{9, 5}));
  EXPECT_EQ(metreText(o1k, o1k.upperCorner().x), "1000.1");
  EXPECT_EQ(metreText(o1k, o1k.origin().x), "1000");
  // UTM: the origin's own decimals are kept.
  const OccupancyGrid utm(20, 20, 0.05, {523456.78, 4501234.56});
  EXPECT_EQ(metreText(utm, utm.cellCenter({0, 19})), "(523456.805, 4501235.535) m");
  EXPECT_EQ(metreText(utm, utm.upperCorner()), "(523457.78, 4501235.56) m");
  EXPECT_EQ(metreText(utm, utm.origin()), "(523456.78, 4501234.56) m");
  // Trailing zeros dropped, no negative zero, no binary noise, infinities named.
  const OccupancyGrid g(4, 4, 0.08, {-8.0, 0.1 + 0.2});
  EXPECT_EQ(metreText(g, -8.0), "-8");
  EXPECT_EQ(metreText(g, -0.0), "0");
  EXPECT_EQ(metreText(g, 0.1 + 0.2), "0.3");
  EXPECT_EQ(metreText(g, g.cellCenter({1, 0}).x), "-7.88");
  EXPECT_EQ(metreText(g, -std::numeric_limits<double>::infinity()), "-inf");
}
