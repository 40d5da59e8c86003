// DQNPlanner with a canonical-frame model: its path on each of the 8 transforms of a map and query is the
// transformed path, cell for cell (the planner maps the network's canonical scores back to world moves).
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "../maps/TempDir.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/DQNPlanner.h"
#include "ompl_dqn/plugin/GridSetup.h"

using namespace ompl_dqn;
namespace ob = ompl::base;

namespace {

maps::Cell transformed(int s, maps::Cell c, int n) { return learning::transformCell(s, c, n, n); }

// The status and cells of DQNPlanner's path (exact, or approximate to the visited cell nearest the goal) for
// (start, goal) on the map transformed by s.
std::pair<ob::PlannerStatus::StatusType, std::vector<maps::Cell>> plannedCells(
    const std::string& model, const maps::OccupancyGrid& world, int s, maps::Cell start, maps::Cell goal) {
  const int n = world.width();
  auto grid = std::make_shared<maps::OccupancyGrid>(learning::transformGrid(world, s));
  auto ss = plugin::makeGridSetup(grid, transformed(s, start, n), transformed(s, goal, n));
  auto planner = std::make_shared<plugin::DQNPlanner>(ss->getSpaceInformation());
  planner->setModel(model);
  ss->setPlanner(planner);
  std::vector<maps::Cell> cells;
  const ob::PlannerStatus status = ss->solve(1.0);
  for (const ob::State* st : ss->getSolutionPath().getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    cells.push_back(grid->worldToCell(maps::WorldPoint{v->values[0], v->values[1]}));
  }
  return {status, cells};
}

}  // namespace

TEST(DQNPlanner, CanonicalFrameModelPlansTheTransformedPathUnderAllEightSymmetries) {
  TempDir dir;
  std::mt19937_64 rng(7);
  learning::Model m;
  m.encoder.canonicalFrame = true;
  m.network =
      learning::Mlp({learning::ObservationEncoder(m.encoder).size(), 32, 32, learning::kActions}, rng);
  const std::string file = dir.file("canonical.model");
  learning::saveModel(m, file);
  maps::Rng wr(13);
  int exact = 0;
  std::size_t cells = 0;
  for (int k = 0; k < 6; ++k) {
    const maps::RandomWorld w = maps::generateRandomWorld(maps::complexWorld(), wr);
    const auto [status, base] = plannedCells(file, w.grid, 0, w.start, w.goal);
    exact += status == ob::PlannerStatus::EXACT_SOLUTION;
    cells += base.size();
    for (int s = 1; s < learning::kSymmetries; ++s) {
      const auto [st, p] = plannedCells(file, w.grid, s, w.start, w.goal);
      EXPECT_EQ(st, status) << "world " << k << " symmetry " << s;
      ASSERT_EQ(p.size(), base.size()) << "world " << k << " symmetry " << s;
      for (std::size_t i = 0; i < p.size(); ++i)
        EXPECT_EQ(p[i], transformed(s, base[i], 20)) << "world " << k << " symmetry " << s << " cell " << i;
    }
  }
  EXPECT_GE(exact, 1);
  EXPECT_GT(cells, 6u * 5u);  // the paths are not trivial
}
