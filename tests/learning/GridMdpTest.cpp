#include <gtest/gtest.h>

#include <cmath>

#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using learning::GridMdp;
using learning::StepResult;

namespace {
enum { N, NE, E, SE, S, SW, W, NW };
learning::MdpConfig plain() {
  learning::MdpConfig c;
  c.progressTerm = false;
  return c;
}
}  // namespace

TEST(GridMdp, RewardIsEquationOne) {
  maps::OccupancyGrid g(5, 5);
  GridMdp m(g, {0, 0}, {4, 0}, plain());  // c = 4
  StepResult r = m.step(N);               // to (0, 1): a = 1, b = sqrt(17)
  EXPECT_NEAR(r.reward, 1.0 - (1.0 + std::sqrt(17.0)) / 4.0, 1e-12);
  EXPECT_FALSE(r.terminal);
  r = m.step(SE);  // to (1, 0): on the start-goal line, a + b = c
  EXPECT_NEAR(r.reward, 0.0, 1e-12);
  m.step(E);
  m.step(E);
  r = m.step(E);  // the goal
  EXPECT_DOUBLE_EQ(r.reward, 1.0);
  EXPECT_TRUE(r.terminal && r.reachedGoal);
  EXPECT_TRUE(m.done());
  // Far away the reward is clipped at -1.
  maps::OccupancyGrid big(40, 3);
  GridMdp far(big, {0, 1}, {1, 1}, plain());
  EXPECT_DOUBLE_EQ(far.shapedDistanceReward({30, 1}), -1.0);
}

TEST(GridMdp, CollisionsAreTerminalAtMinusOneAndTheAgentStays) {
  maps::OccupancyGrid g(3, 3);
  g.set(1, 0, maps::CellState::Occupied);
  {
    GridMdp m(g, {0, 0}, {2, 2}, plain());
    const StepResult r = m.step(E);  // into the obstacle
    EXPECT_DOUBLE_EQ(r.reward, -1.0);
    EXPECT_TRUE(r.terminal && r.collided);
    EXPECT_EQ(m.agent(), (maps::Cell{0, 0}));
  }
  {
    GridMdp m(g, {0, 0}, {2, 2}, plain());
    EXPECT_TRUE(m.step(SW).collided);  // off the map
  }
  {
    GridMdp m(g, {0, 1}, {2, 2}, plain());
    EXPECT_TRUE(m.step(SE).collided);  // (0,1) -> (1,0) is the obstacle itself
  }
  {
    GridMdp m(g, {0, 0}, {2, 2}, plain());
    EXPECT_TRUE(m.step(NE).collided);  // (0,0) -> (1,1) cuts the corner of (1,0)
  }
}

TEST(GridMdp, StepLimitTruncatesWithoutTerminating) {
  maps::OccupancyGrid g(4, 4);
  learning::MdpConfig c = plain();
  c.maxSteps = 3;
  GridMdp m(g, {0, 0}, {3, 3}, c);
  EXPECT_FALSE(m.step(N).truncated);
  EXPECT_FALSE(m.step(S).truncated);
  const StepResult r = m.step(N);
  EXPECT_TRUE(r.truncated);
  EXPECT_FALSE(r.terminal);
  EXPECT_TRUE(m.done());
  EXPECT_EQ(m.visits()[g.index(0, 1)], 2);
  EXPECT_THROW(m.step(N), std::logic_error);
  GridMdp automatic(g, {0, 0}, {3, 3});
  EXPECT_EQ(automatic.maxSteps(), 32);
}

TEST(GridMdp, ProgressTermIsPotentialBased) {
  // Sum_t gamma^t F_t = gamma^T Phi(s_T) - Phi(s_0) over random episodes, s_T the agent's final cell.
  maps::Rng rng(4);
  for (int ep = 0; ep < 200; ++ep) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::simpleWorld(), rng);
    learning::MdpConfig c;
    c.gamma = 0.9;
    c.maxSteps = 25;
    GridMdp m(w.grid, w.start, w.goal, c);
    const double phi0 = m.potential(m.start());
    double sum = 0.0, disc = 1.0;
    StepResult r;
    while (!m.done()) {
      r = m.step(static_cast<int>(maps::uniformBelow(rng, 8)));
      sum += disc * r.progress;
      disc *= c.gamma;
    }
    const double phiT = m.potential(m.agent());  // 0 when the goal was reached
    EXPECT_NEAR(sum, disc * phiT - phi0, 1e-12);
  }
}

TEST(GridMdp, AStepCostChargesEachMoveItsLengthButNotACollision) {
  maps::OccupancyGrid g(5, 5);
  g.set(2, 2, maps::CellState::Occupied);
  learning::MdpConfig c = plain();
  c.stepCost = 0.1;
  GridMdp m(g, {0, 0}, {4, 0}, c);  // c = 4
  StepResult r = m.step(N);         // to (0, 1), straight: a = 1, b = sqrt(17)
  EXPECT_NEAR(r.reward, 1.0 - (1.0 + std::sqrt(17.0)) / 4.0 - 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(r.stepCost, 0.1);
  r = m.step(SE);  // to (1, 0), diagonal: on the start-goal line, (1) is 0
  EXPECT_NEAR(r.reward, -0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(r.stepCost, 0.1 * std::sqrt(2.0), 1e-12);
  m.step(E);
  m.step(E);
  r = m.step(E);  // the goal: +1 less the move's cost
  EXPECT_NEAR(r.reward, 0.9, 1e-12);
  GridMdp blocked(g, {2, 1}, {4, 0}, c);
  r = blocked.step(N);  // into (2, 2): -1, no step cost
  EXPECT_TRUE(r.collided);
  EXPECT_DOUBLE_EQ(r.reward, -1.0);
  EXPECT_DOUBLE_EQ(r.stepCost, 0.0);
  c.stepCost = 1.5;
  EXPECT_THROW(GridMdp(g, {0, 0}, {4, 0}, c), std::invalid_argument);
  c.stepCost = -0.1;
  EXPECT_THROW(GridMdp(g, {0, 0}, {4, 0}, c), std::invalid_argument);
}

TEST(GridMdp, RejectsBadEndpointsAndOptions) {
  maps::OccupancyGrid g(3, 3);
  g.set(1, 1, maps::CellState::Occupied);
  EXPECT_THROW(GridMdp(g, {1, 1}, {0, 0}), std::invalid_argument);
  EXPECT_THROW(GridMdp(g, {0, 0}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(GridMdp(g, {0, 0}, {0, 0}), std::invalid_argument);
  learning::MdpConfig c;
  c.gamma = 1.5;
  EXPECT_THROW(GridMdp(g, {0, 0}, {2, 2}, c), std::invalid_argument);
}

TEST(ObservationEncoder, WindowVisitedChannelAndGoalFeatures) {
  maps::OccupancyGrid g(5, 5);
  g.set(3, 2, maps::CellState::Occupied);
  learning::EncoderConfig ec;
  ec.radius = 1;
  ec.distanceScale = 10.0;
  const learning::ObservationEncoder enc(ec);
  ASSERT_EQ(enc.size(), 9 * 2 + 3);
  GridMdp m(g, {2, 2}, {2, 4}, {});
  std::vector<float> o(enc.size());
  enc.encode(m, o.data());
  // Window index (dy + 1) * 3 + (dx + 1): the obstacle at dx = +1, dy = 0 is index 5.
  for (int k = 0; k < 9; ++k) EXPECT_EQ(o[k], k == 5 ? 1.0f : 0.0f) << k;
  EXPECT_EQ(o[9 + 4], 1.0f);  // the start is visited
  EXPECT_FLOAT_EQ(o[18], 0.0f);
  EXPECT_FLOAT_EQ(o[19], 1.0f);  // goal straight north (+y)
  EXPECT_FLOAT_EQ(o[20], 0.2f);  // 2 / 10
  m.step(0);                     // N to (2, 3)
  enc.encode(m, o.data());
  EXPECT_EQ(o[9 + 1], 1.0f);  // (2, 2) is now below: dy = -1, dx = 0 -> index 1
  GridMdp corner(g, {0, 0}, {4, 4}, {});
  enc.encode(corner, o.data());
  EXPECT_EQ(o[0], 1.0f);  // out of bounds is an obstacle
  EXPECT_EQ(o[4], 0.0f);
  learning::EncoderConfig bad;
  bad.radius = 0;
  EXPECT_THROW(learning::ObservationEncoder{bad}, std::invalid_argument);
}

TEST(ObservationEncoder, AVisitCapCountsVisitsUntilItSaturates) {
  const maps::OccupancyGrid g(5, 5);
  learning::EncoderConfig ec;
  ec.radius = 1;
  ec.visitCap = 4;
  const learning::ObservationEncoder enc(ec);
  std::vector<std::uint16_t> visits(g.size(), 0);
  visits[g.index(2, 2)] = 1;  // the agent's cell: window index 4
  visits[g.index(3, 2)] = 3;  // dx = +1: index 5
  visits[g.index(2, 3)] = 9;  // dy = +1: index 7, saturated
  std::vector<float> o(enc.size());
  enc.encode(g, {2, 2}, {0, 0}, visits, o.data());
  EXPECT_FLOAT_EQ(o[9 + 4], 0.25f);
  EXPECT_FLOAT_EQ(o[9 + 5], 0.75f);
  EXPECT_FLOAT_EQ(o[9 + 7], 1.0f);
  EXPECT_FLOAT_EQ(o[9 + 3], 0.0f);
  ec.visitCap = 1;  // the binary channel
  const learning::ObservationEncoder binary(ec);
  binary.encode(g, {2, 2}, {0, 0}, visits, o.data());
  EXPECT_FLOAT_EQ(o[9 + 5], 1.0f);
  EXPECT_FLOAT_EQ(o[9 + 7], 1.0f);
  for (int cap : {0, learning::kMaxVisitCap + 1}) {
    ec.visitCap = cap;
    EXPECT_THROW(learning::ObservationEncoder{ec}, std::invalid_argument) << cap;
  }
}

TEST(ObservationEncoder, CoarseViewHoldsBlockedFractions) {
  maps::OccupancyGrid g(9, 9);
  for (int x = 6; x < 9; ++x)
    g.set(x, 4, maps::CellState::Occupied);  // 3 cells in the block east of the centre
  learning::EncoderConfig ec;
  ec.radius = 1;
  ec.visitedChannel = false;
  ec.coarseRadius = 1;
  ec.coarseBlock = 3;
  const learning::ObservationEncoder enc(ec);
  ASSERT_EQ(enc.size(), 9 + 9 + 3);
  GridMdp m(g, {4, 4}, {0, 0}, {});
  std::vector<float> o(enc.size());
  enc.encode(m, o.data());
  const float* coarse = o.data() + 9;       // block (bx, by) at index (by + 1) * 3 + (bx + 1)
  EXPECT_FLOAT_EQ(coarse[5], 3.0f / 9.0f);  // east block: x 6..8, y 3..5
  EXPECT_FLOAT_EQ(coarse[4], 0.0f);
  EXPECT_FLOAT_EQ(coarse[3], 0.0f);
  GridMdp corner(g, {1, 1}, {8, 8}, {});
  enc.encode(corner, o.data());
  EXPECT_FLOAT_EQ(coarse[0], 1.0f);  // south-west block x -3..-1, y -3..-1: all outside
  EXPECT_FLOAT_EQ(coarse[4], 0.0f);
}

TEST(ObservationEncoder, CoarseVisitedChannelHoldsVisitedFractionsAfterTheBlockedOnes) {
  maps::OccupancyGrid g(9, 9);
  g.set(7, 4, maps::CellState::Occupied);
  learning::EncoderConfig ec;
  ec.radius = 1;
  ec.visitedChannel = false;
  ec.coarseRadius = 1;
  ec.coarseBlock = 3;
  ec.coarseVisited = true;
  ec.visitCap = 2;
  const learning::ObservationEncoder enc(ec);
  ASSERT_EQ(enc.size(), 9 + 9 + 9 + 3);
  std::vector<std::uint16_t> visits(g.size(), 0);
  visits[g.index(6, 3)] = 1;  // east block (x 6..8, y 3..5): 1/2 + 1 (saturated) + 1/2, over 9 cells
  visits[g.index(8, 5)] = 5;
  visits[g.index(6, 5)] = 1;
  visits[g.index(4, 4)] = 2;  // the agent's block: 1 over 9
  visits[g.index(0, 8)] = 2;  // north-west block (x 0..2, y 6..8): 1 over 9
  std::vector<float> o(enc.size());
  enc.encode(g, {4, 4}, {0, 0}, visits, o.data());
  const float* blocked = o.data() + 9;
  const float* visited = blocked + 9;  // block (bx, by) at index (by + 1) * 3 + (bx + 1)
  EXPECT_FLOAT_EQ(blocked[5], 1.0f / 9.0f);
  EXPECT_FLOAT_EQ(visited[5], 2.0f / 9.0f);
  EXPECT_FLOAT_EQ(visited[4], 1.0f / 9.0f);
  EXPECT_FLOAT_EQ(visited[6], 1.0f / 9.0f);
  for (int b : {0, 1, 2, 3, 7, 8}) EXPECT_FLOAT_EQ(visited[b], 0.0f) << b;
  // Out of the map is not visited; a block partly outside counts its cells inside over b * b.
  enc.encode(g, {0, 8}, {4, 4}, visits, o.data());
  EXPECT_FLOAT_EQ(visited[4], 1.0f / 9.0f);  // x -1..1, y 7..9: (0, 8) inside
  EXPECT_FLOAT_EQ(blocked[4], 5.0f / 9.0f);  // its 5 cells outside
  EXPECT_FLOAT_EQ(visited[7], 0.0f);         // y 10..12: outside
  EXPECT_FLOAT_EQ(blocked[7], 1.0f);
}
