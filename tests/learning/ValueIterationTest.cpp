#include <gtest/gtest.h>

#include <cmath>

#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/maps/GridSearch.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

// On a 3 x 3 grid with one obstacle, value iteration gives Q*; DQN trained on every (cell, action) transition
// with a fixed seed must come within 0.05 of it everywhere.
TEST(DqnAgent, LearnsQStarOfATinyGrid) {
  maps::OccupancyGrid g(3, 3);
  g.set(1, 1, maps::CellState::Occupied);
  const maps::Cell start{0, 0}, goal{2, 2};
  MdpConfig mc;
  mc.progressTerm = false;
  const double gamma = 0.9;
  const GridMdp rewards(g, start, goal, mc);  // reward (1) of a cell: shapedDistanceReward
  std::vector<maps::Cell> cells;
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      if (g.isFree(x, y) && maps::Cell{x, y} != goal) cells.push_back({x, y});

  // Value iteration over cells (the observation below is Markov in the cell: no visited channel).
  std::vector<std::array<double, 8>> q(9);
  for (auto& row : q) row.fill(0.0);
  for (int it = 0; it < 500; ++it)
    for (const maps::Cell& c : cells)
      for (int a = 0; a < 8; ++a) {
        if (!maps::moveAllowed(g, c, maps::kMoveDx[a], maps::kMoveDy[a])) {
          q[g.index(c.x, c.y)][a] = -1.0;
          continue;
        }
        const maps::Cell n{c.x + maps::kMoveDx[a], c.y + maps::kMoveDy[a]};
        if (n == goal) {
          q[g.index(c.x, c.y)][a] = 1.0;
          continue;
        }
        const auto& next = q[g.index(n.x, n.y)];
        q[g.index(c.x, c.y)][a] =
            rewards.shapedDistanceReward(n) + gamma * *std::max_element(next.begin(), next.end());
      }

  EncoderConfig ec;
  ec.radius = 1;
  ec.visitedChannel = false;
  const ObservationEncoder enc(ec);
  const std::vector<std::uint16_t> noVisits(g.size(), 0);
  TransitionStore store(64, enc.size());
  std::vector<float> o(enc.size()), o2(enc.size());
  for (const maps::Cell& c : cells)
    for (int a = 0; a < 8; ++a) {
      enc.encode(g, c, goal, noVisits, o.data());
      const bool ok = maps::moveAllowed(g, c, maps::kMoveDx[a], maps::kMoveDy[a]);
      const maps::Cell n = ok ? maps::Cell{c.x + maps::kMoveDx[a], c.y + maps::kMoveDy[a]} : c;
      enc.encode(g, n, goal, noVisits, o2.data());
      const bool terminal = !ok || n == goal;
      const double r = !ok ? -1.0 : n == goal ? 1.0 : rewards.shapedDistanceReward(n);
      store.push(
          {o.data(), o2.data(), a, static_cast<float>(r), terminal ? 0.0f : static_cast<float>(gamma), 0});
    }

  AgentConfig c;
  c.hidden = {64, 64};
  c.gamma = gamma;
  c.adam.learningRate = 1e-3;
  c.targetSync = 100;
  c.doubleDqn = false;
  c.loss = TdLoss::Squared;
  std::mt19937_64 rng(7);
  DqnAgent agent(enc.size(), c, rng);
  UniformReplay replay;
  std::vector<std::size_t> batch;
  for (int k = 0; k < 6000; ++k) {
    replay.sample(store, 32, rng, batch);
    agent.update(store, batch);
  }
  double worst = 0.0;
  for (const maps::Cell& cell : cells) {
    enc.encode(g, cell, goal, noVisits, o.data());
    float qv[8];
    agent.qValues(o.data(), qv);
    for (int a = 0; a < 8; ++a) worst = std::max(worst, std::abs(qv[a] - q[g.index(cell.x, cell.y)][a]));
  }
  EXPECT_LT(worst, 0.05);
}
