#include <gtest/gtest.h>

#include <cmath>

#include "ompl_dqn/maps/GridSegment.h"

using namespace ompl_dqn::maps;

TEST(GridSegment, DiagonalBetweenCentresNeedsBothOrthogonalNeighbours) {
  OccupancyGrid g(2, 2, 0.08, {1.0, -3.0});
  const WorldPoint a = g.cellCenter({0, 0}), b = g.cellCenter({1, 1});
  EXPECT_TRUE(segmentFree(g, a, b));
  g.set(1, 0, CellState::Occupied);
  EXPECT_FALSE(segmentFree(g, a, b));  // touches the corner of (1, 0)
  g.set(1, 0, CellState::Free);
  g.set(0, 1, CellState::Occupied);
  EXPECT_FALSE(segmentFree(g, a, b));
}

TEST(GridSegment, PinchBetweenTwoCornerTouchingObstaclesIsClosed) {
  OccupancyGrid g(2, 2);
  g.set(1, 0, CellState::Occupied);
  g.set(0, 1, CellState::Occupied);
  // Through the shared corner point (1, 1), at any angle.
  EXPECT_FALSE(segmentFree(g, {0.2, 0.7}, {1.8, 1.3}));
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {1.5, 1.5}));
  EXPECT_FALSE(segmentFree(g, {0.9, 0.95}, {1.1, 1.05}));
}

TEST(GridSegment, StraightMovesAndBorders) {
  OccupancyGrid g(3, 2);
  g.set(1, 1, CellState::Occupied);
  EXPECT_TRUE(segmentFree(g, {0.5, 0.5}, {2.5, 0.5}));
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {2.5, 1.5}));
  // Along the border y = 1 between free row 0 and the obstacle: it touches the obstacle.
  EXPECT_FALSE(segmentFree(g, {0.5, 1.0}, {2.5, 1.0}));
  // Leaving the map is a collision.
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {3.5, 0.5}));
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {0.5, -0.2}));
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {1e300, 0.5}));
  EXPECT_FALSE(segmentFree(g, {0.5, 0.5}, {std::nan(""), 0.5}));
}

TEST(GridSegment, FreeFractionStopsBeforeTheFirstBlockedCell) {
  OccupancyGrid g(5, 1);
  g.set(3, 0, CellState::Occupied);
  const double t = freeFraction(g, {0.5, 0.5}, {4.5, 0.5});  // enters cell 3 at x = 3, t = 0.625
  EXPECT_NEAR(t, 0.625, 1e-5);
  EXPECT_LT(t, 0.625);
  EXPECT_DOUBLE_EQ(freeFraction(g, {0.5, 0.5}, {2.5, 0.5}), 1.0);
  EXPECT_LT(freeFraction(g, {3.5, 0.5}, {0.5, 0.5}), 0.0);
}
