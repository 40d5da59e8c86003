#include <gtest/gtest.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sqlite3.h>

#include <filesystem>

#include "../maps/TempDir.h"
#include "ompl_dqn/maps/RandomWorld.h"
#include "ompl_dqn/plugin/GridBenchmark.h"

using namespace ompl_dqn;

namespace {

int countRows(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  int n = -1;
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW)
    n = sqlite3_column_int(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(h);
  return n;
}

}  // namespace

TEST(GridBenchmark, LogBecomesADatabaseWithOneRowPerRun) {
  TempDir dir;
  ompl::RNG::setSeed(5);
  maps::Rng rng(2);
  maps::RandomWorldOptions o = maps::complexWorld();
  o.solvableOnly = true;
  plugin::GridBenchmarkConfig c;
  for (int i = 0; i < 3; ++i) {
    maps::RandomWorld w = maps::generateRandomWorld(o, rng);
    c.queries.push_back({std::make_shared<maps::OccupancyGrid>(std::move(w.grid)), w.start, w.goal, "w"});
  }
  c.planners = {"RRTConnect", "GridAStar", "GridDijkstra"};
  c.runsPerQuery = 2;
  c.timeLimit = 1.0;
  std::filesystem::create_directories(dir.file("runs/O'Brien"));
  c.logFile = dir.file("runs/O'Brien/b.log");  // a quote in the path is an ordinary character
  std::size_t pathsSeen = 0;
  const plugin::GridBenchmarkResult r =
      plugin::runGridBenchmark(c, [&](const std::string&, std::size_t,
                                      const std::vector<maps::WorldPoint>& p) { pathsSeen += !p.empty(); });
  ASSERT_EQ(r.runs.size(), 18u);
  EXPECT_EQ(pathsSeen, 18u);
  for (const auto& s : r.summaries) {
    EXPECT_EQ(s.runs, 6u);
    EXPECT_EQ(s.successes, 6u) << s.planner;
    EXPECT_EQ(s.incorrectPaths, 0u) << s.planner;
  }
  EXPECT_NEAR(r.summaries[1].medianRatio, 1.0, 1e-6);  // GridAStar is optimal
  EXPECT_NEAR(r.summaries[2].medianRatio, 1.0, 1e-6);
  // Every query was visited: two runs each, per planner.
  for (std::size_t q = 0; q < 3; ++q) {
    int n = 0;
    for (const auto& run : r.runs) n += run.query == q && run.planner == "GridAStar";
    EXPECT_EQ(n, 2);
  }

  const std::string db = dir.file("runs/O'Brien/b.db");
  const bool strayBefore = std::filesystem::exists("benchmark.db");
  plugin::writeBenchmarkDatabase(c.logFile, db);
  EXPECT_EQ(std::filesystem::exists("benchmark.db"), strayBefore);  // no database in the working directory
  EXPECT_EQ(countRows(db, "SELECT COUNT(*) FROM runs"), 18);
  EXPECT_EQ(countRows(db, "SELECT COUNT(*) FROM plannerConfigs"), 3);
  EXPECT_EQ(countRows(db, "SELECT COUNT(DISTINCT query) FROM runs"), 3);
}

TEST(GridBenchmark, RejectsMixedExtentsAndUnknownPlanners) {
  plugin::GridBenchmarkConfig c;
  c.queries.push_back({std::make_shared<maps::OccupancyGrid>(5, 5), {0, 0}, {4, 4}, "a"});
  c.planners = {"NoSuchPlanner"};
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.planners = {"GridAStar"};
  c.queries.push_back({std::make_shared<maps::OccupancyGrid>(6, 5), {0, 0}, {4, 4}, "b"});
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(GridBenchmark, RefusesAModelNamedLikeAPlannerAndDuplicateNames) {
  plugin::GridBenchmarkConfig c;
  c.queries.push_back({std::make_shared<maps::OccupancyGrid>(5, 5), {0, 0}, {4, 4}, "a"});
  c.planners = {"GridAStar", "gridastar", "gridastar_plain"};
  c.models = {{"gridastar", "m.model"}};
  try {
    c.validate();
    FAIL() << "a model named like a planner was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("model name 'gridastar' collides with the planner 'GridAStar'"),
              std::string::npos)
        << e.what();
  }
  c.models.clear();
  c.planners = {"GridAStar", "RRTConnect", "gridASTAR"};
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.planners = {"GridAStar", "RRTConnect"};
  EXPECT_NO_THROW(c.validate());
}

TEST(GridBenchmark, AStopRequestEndsTheBenchmarkBetweenRuns) {
  plugin::GridBenchmarkConfig c;
  c.queries.push_back({std::make_shared<maps::OccupancyGrid>(5, 5), {0, 0}, {4, 4}, "a"});
  c.planners = {"GridAStar"};
  c.runsPerQuery = 100;
  int polls = 0;
  c.stop = [&] { return ++polls == 3; };
  ompl::msg::OutputHandler* before = ompl::msg::getOutputHandler();
  EXPECT_THROW(plugin::runGridBenchmark(c), plugin::BenchmarkStopped);
  EXPECT_EQ(polls, 3);                               // polled before each run, stopped before the third
  EXPECT_EQ(ompl::msg::getOutputHandler(), before);  // OMPL's output is restored
}
