#include <gtest/gtest.h>

#include <boost/crc.hpp>
#include <cstring>
#include <fstream>
#include <iterator>

#include "../ExpectError.h"
#include "../maps/TempDir.h"
#include "ompl_dqn/learning/DqnAgent.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/maps/RandomWorld.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

// Symmetry s applied to cell c of an n x n map (about the map's centre).
maps::Cell transformed(int s, maps::Cell c, int n) { return transformCell(s, c, n, n); }

maps::OccupancyGrid transformed(int s, const maps::OccupancyGrid& g) { return transformGrid(g, s); }

// Paths of the safeguarded rollout of a fixed-seed untrained network on 8 transforms of one query; true when
// each is the transformed path of the identity's, cell for cell.
bool equivariant(const maps::RandomWorld& w, maps::Cell start, maps::Cell goal, bool canonical,
                 int* pathLength = nullptr, bool windowPrior = false, bool coarseVisited = false) {
  EncoderConfig config;
  config.canonicalFrame = canonical;
  config.windowPrior = windowPrior;
  if (coarseVisited) {  // both coarse channels reaching past a 5 x 5 window (5 x 5 blocks of 3 cells)
    config.radius = 2;
    config.coarseRadius = 2;
    config.coarseBlock = 3;
    config.coarseVisited = true;
    config.visitCap = 3;  // counts whose float sums would depend on their order
  }
  const ObservationEncoder encoder(config);
  std::mt19937_64 rng(7);
  Mlp net({encoder.size(), 32, 32, kActions}, rng);
  net.setInputSkip(config.priorOffset());
  const DqnAgent agent(net, AgentConfig{});
  RolloutOptions options = plannerSafeguards();
  if (canonical)
    options.tieFrame = [&](const maps::OccupancyGrid& g, maps::Cell a, maps::Cell t,
                           const std::vector<std::uint16_t>& v) { return encoder.frame(g, a, t, v); };
  const int n = w.grid.width();
  const RolloutResult base = rollout(w.grid, start, goal, networkScorer(agent, encoder), options);
  if (pathLength != nullptr) *pathLength = static_cast<int>(base.path.size());
  bool same = true;
  for (int s = 1; s < kSymmetries; ++s) {
    const maps::OccupancyGrid g = transformed(s, w.grid);
    const RolloutResult r =
        rollout(g, transformed(s, start, n), transformed(s, goal, n), networkScorer(agent, encoder), options);
    same = same && r.path.size() == base.path.size() && r.reached == base.reached;
    for (std::size_t i = 0; same && i < r.path.size(); ++i)
      same = r.path[i] == transformed(s, base.path[i], n);
  }
  return same;
}

}  // namespace

TEST(GridSymmetry, ATransformedRectangularGridHoldsEachCellWhereTheSymmetryTakesIt) {
  maps::OccupancyGrid g(3, 2, 0.5);
  g.set(0, 0, maps::CellState::Occupied);  // bottom-left
  g.set(2, 1, maps::CellState::Unknown);   // top-right
  // Swap x and y (s = 4): 2 x 3, (0, 0) stays, (2, 1) goes to (1, 2).
  const maps::OccupancyGrid t = transformGrid(g, 4);
  ASSERT_EQ(t.width(), 2);
  ASSERT_EQ(t.height(), 3);
  EXPECT_EQ(t.resolution(), 0.5);
  EXPECT_EQ(t.at(0, 0), maps::CellState::Occupied);
  EXPECT_EQ(t.at(1, 2), maps::CellState::Unknown);
  // Negate x (s = 1): (0, 0) goes to (2, 0), (2, 1) to (0, 1).
  const maps::OccupancyGrid m = transformGrid(g, 1);
  EXPECT_EQ(m.at(2, 0), maps::CellState::Occupied);
  EXPECT_EQ(m.at(0, 1), maps::CellState::Unknown);
  // Every symmetry moves every cell; differences of cells transform as offsets.
  for (int s = 0; s < kSymmetries; ++s) {
    const maps::OccupancyGrid u = transformGrid(g, s);
    int moved = 0;
    for (int y = 0; y < 2; ++y)
      for (int x = 0; x < 3; ++x) {
        const maps::Cell c = transformCell(s, {x, y}, 3, 2), o = transformCell(s, {0, 0}, 3, 2);
        EXPECT_EQ(u.at(c), g.at(x, y)) << s;
        const Offset d = applySymmetry(s, x, y);
        EXPECT_EQ(c.x - o.x, d.x) << s;
        EXPECT_EQ(c.y - o.y, d.y) << s;
        moved += c.x != x || c.y != y;
      }
    EXPECT_EQ(moved > 0, s != 0) << s;
  }
}

TEST(GridSymmetry, InverseUndoesAndActionsFollowTheirOffsets) {
  for (int s = 0; s < kSymmetries; ++s)
    for (int a = 0; a < kActions; ++a) {
      const Offset o = invertSymmetry(s, maps::kMoveDx[a], maps::kMoveDy[a]);
      const Offset back = applySymmetry(s, o.x, o.y);
      EXPECT_EQ(back.x, maps::kMoveDx[a]);
      EXPECT_EQ(back.y, maps::kMoveDy[a]);
      const int b = applySymmetryToAction(s, a);
      EXPECT_EQ(applySymmetry(s, maps::kMoveDx[a], maps::kMoveDy[a]).x, maps::kMoveDx[b]);
    }
  // Off the octant borders one symmetry takes a goal offset to dx >= dy >= 0; on a border two; at 0 all 8.
  EXPECT_EQ(canonicalSymmetries(3, 1), 1u);        // already canonical: the identity
  EXPECT_EQ(canonicalSymmetries(-1, 3), 1u << 5);  // negate x, then swap: (3, 1)
  EXPECT_EQ(canonicalSymmetries(2, 2), (1u << 0) | (1u << 4));
  EXPECT_EQ(canonicalSymmetries(0, -4), (1u << 6) | (1u << 7));
  EXPECT_EQ(canonicalSymmetries(0, 0), 255u);
}

TEST(CanonicalFrame, OffByDefaultAndTheObservationIsTheWorldFrames) {
  EXPECT_FALSE(EncoderConfig{}.canonicalFrame);
  maps::OccupancyGrid g(9, 9);
  g.set(5, 4, maps::CellState::Occupied);  // east of the agent
  const std::vector<std::uint16_t> visits(g.size(), 0);
  EncoderConfig c;
  c.radius = 1;
  c.visitedChannel = false;
  const ObservationEncoder world(c);
  c.canonicalFrame = true;
  const ObservationEncoder canonical(c);
  std::vector<float> o(static_cast<std::size_t>(world.size()));
  // Goal to the north: the world frame keeps it at (0, 1); the canonical frame turns it to +x (swap).
  EXPECT_EQ(world.encode(g, {4, 4}, {4, 8}, visits, o.data()), 0);
  EXPECT_EQ(o[1 * 3 + 2], 1.0f);  // the obstacle at (+1, 0)
  EXPECT_FLOAT_EQ(o[10], 1.0f);   // goal dy / d
  const int s = canonical.encode(g, {4, 4}, {4, 8}, visits, o.data());
  EXPECT_EQ(s, 4);                // swap only: (0, 4) -> (4, 0)
  EXPECT_EQ(o[2 * 3 + 1], 1.0f);  // the obstacle is now at (0, +1)
  EXPECT_FLOAT_EQ(o[9], 1.0f);    // goal dx / d
  EXPECT_FLOAT_EQ(o[10], 0.0f);
  // The canonical action E (toward the goal) is the world's N.
  float canon[kActions] = {0, 0, 5, 0, 0, 0, 0, 0}, worldScores[kActions];
  scoresToWorld(s, canon, worldScores);
  EXPECT_EQ(worldScores[0], 5.0f);
}

TEST(CanonicalFrame, SafeguardedNetworkRolloutIsEquivariantUnderAllEightSymmetries) {
  maps::Rng rng(21);
  int queries = 0, notEquivariantWithout = 0, steps = 0;
  for (int k = 0; k < 12; ++k) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), rng);
    // The paper's corner query (on the diagonal: the border rule decides) and a random free pair.
    maps::Cell a{0, 0}, b{0, 0};
    do {
      a = {static_cast<int>(maps::uniformBelow(rng, 20)), static_cast<int>(maps::uniformBelow(rng, 20))};
      b = {static_cast<int>(maps::uniformBelow(rng, 20)), static_cast<int>(maps::uniformBelow(rng, 20))};
    } while (!w.grid.isFree(a) || !w.grid.isFree(b) || a == b);
    for (const auto& [start, goal] : {std::pair{w.start, w.goal}, std::pair{a, b}}) {
      int length = 0;
      EXPECT_TRUE(equivariant(w, start, goal, true, &length)) << "world " << k;
      EXPECT_TRUE(equivariant(w, start, goal, true, nullptr, true)) << "world " << k << ", window prior";
      EXPECT_TRUE(equivariant(w, start, goal, true, nullptr, true, true))
          << "world " << k << ", coarse views";
      steps += length;
      notEquivariantWithout += !equivariant(w, start, goal, false);
      ++queries;
    }
  }
  EXPECT_GT(steps, queries * 5);                  // the paths are not trivial
  EXPECT_GT(notEquivariantWithout, queries / 2);  // the world frame is not equivariant: the test can fail
}

TEST(CanonicalFrame, RecordedInTheModelFileAndVersionTwoFilesLoadWithoutIt) {
  TempDir dir;
  std::mt19937_64 rng(3);
  Model m;
  m.encoder.radius = 2;
  m.encoder.canonicalFrame = true;
  m.network = Mlp({m.encoder.size(), 8, kActions}, rng);
  saveModel(m, dir.file("v3.model"));
  EXPECT_TRUE(loadModel(dir.file("v3.model")).encoder.canonicalFrame);
  // The same model as a version 2 file: no canonical-frame, window-prior, visit-cap, coarse-visited,
  // prior-radius and network-head bytes after the encoder's 21.
  m.encoder.canonicalFrame = false;
  saveModel(m, dir.file("v3off.model"));
  std::ifstream in(dir.file("v3off.model"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.erase(20 + 21, 12);
  const std::uint32_t version = 2;
  const std::uint64_t length = bytes.size();
  std::memcpy(&bytes[8], &version, 4);
  std::memcpy(&bytes[12], &length, 8);
  boost::crc_32_type crc;
  crc.process_bytes(bytes.data(), bytes.size() - 4);
  const std::uint32_t sum = crc.checksum();
  std::memcpy(&bytes[bytes.size() - 4], &sum, 4);
  const Model old = loadModel(dir.write("v2.model", bytes));
  EXPECT_FALSE(old.encoder.canonicalFrame);
  EXPECT_EQ(old.encoder, m.encoder);
  // Older than 2 is refused, naming both ends of what this build reads.
  const std::uint32_t one = 1;
  std::memcpy(&bytes[8], &one, 4);
  expectErrorNaming<ModelFileError>([&] { loadModel(dir.write("v1.model", bytes)); },
                                    {"v1.model", "version 1", "2 to " + std::to_string(kModelVersion)});
}

TEST(CanonicalFrame, AnEvenCoarseBlockIsRefused) {
  EncoderConfig c;
  c.canonicalFrame = true;
  c.coarseRadius = 2;
  c.coarseBlock = 4;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.coarseBlock = 5;
  EXPECT_NO_THROW(c.validate());
  c.coarseVisited = true;  // the coarse visited channel needs the coarse view
  EXPECT_NO_THROW(c.validate());
  c.coarseRadius = 0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

#include "ompl_dqn/learning/ExactCost.h"
#include "ompl_dqn/learning/Screening.h"

TEST(GridSymmetry, WorldActionInvertsTheActionMapAndSetsFollowTheirActions) {
  for (int s = 0; s < kSymmetries; ++s)
    for (int a = 0; a < kActions; ++a) {
      EXPECT_EQ(worldAction(s, applySymmetryToAction(s, a)), a);
      EXPECT_EQ(applySymmetryToAction(s, worldAction(s, a)), a);
      EXPECT_EQ(applySymmetryToActions(s, static_cast<std::uint8_t>(1u << a)),
                1u << applySymmetryToAction(s, a));
    }
  EXPECT_EQ(applySymmetryToActions(5, 0), 0u);
  EXPECT_EQ(applySymmetryToActions(3, 0xff), 0xffu);
  // Symmetry 1 negates x: N (0) stays, NE (1) becomes NW (7), E (2) becomes W (6).
  EXPECT_EQ(applySymmetryToActions(1, 0b111), (1u << 0) | (1u << 7) | (1u << 6));
}

TEST(CanonicalFrame, LabelsRegretsAndScreeningCodesInAStatesFrameAreTheTransformedMapsOwn) {
  // On the map transformed by T, the world label and code at T(cell) equal the ones at cell seen in frame
  // T: what the trainer stores for a state encoded in frame T is what the transformed map shows.
  maps::RandomWorldOptions o = maps::complexWorld();
  o.solvableOnly = true;
  maps::Rng rng(11);
  const maps::RandomWorld w = maps::generateRandomWorld(o, rng);
  const int n = w.grid.width();
  OptimalMoveLabels base;
  base.reset(w.grid, w.goal);
  int labelled = 0;
  for (int s = 0; s < kSymmetries; ++s) {
    const maps::OccupancyGrid g = transformed(s, w.grid);
    OptimalMoveLabels t;
    t.reset(g, transformed(s, w.goal, n));
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const maps::Cell c{x, y}, tc = transformed(s, c, n);
        const MoveLabel inFrame = base.at(c, s), own = t.at(tc, 0);
        EXPECT_EQ(inFrame.optimal, own.optimal) << "symmetry " << s << " cell " << x << "," << y;
        for (int a = 0; a < kActions; ++a)
          EXPECT_FLOAT_EQ(inFrame.regret[a], own.regret[a]) << "symmetry " << s << " action " << a;
        EXPECT_EQ(screeningCode(w.grid, c, s), screeningCode(g, tc)) << "symmetry " << s;
        labelled += base.at(c, 0).optimal != 0;
      }
  }
  EXPECT_GT(labelled, 8 * 200);  // most free cells carry a label
}
