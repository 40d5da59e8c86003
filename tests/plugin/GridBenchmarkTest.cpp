#include <gtest/gtest.h>
#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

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

std::string textOf(const std::string& db, const std::string& sql) {
  sqlite3* h = nullptr;
  EXPECT_EQ(sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* st = nullptr;
  std::string text = "(no row)";
  if (sqlite3_prepare_v2(h, sql.c_str(), -1, &st, nullptr) == SQLITE_OK && sqlite3_step(st) == SQLITE_ROW &&
      sqlite3_column_text(st, 0) != nullptr)
    text = reinterpret_cast<const char*>(sqlite3_column_text(st, 0));
  sqlite3_finalize(st);
  sqlite3_close(h);
  return text;
}

// Complex paper worlds (solvable), the same for every call.
std::vector<plugin::GridQuery> paperWorlds(int n) {
  maps::Rng rng(4);
  maps::RandomWorldOptions o = maps::complexWorld();
  o.solvableOnly = true;
  std::vector<plugin::GridQuery> queries;
  for (int i = 0; i < n; ++i) {
    maps::RandomWorld w = maps::generateRandomWorld(o, rng);
    queries.push_back({std::make_shared<maps::OccupancyGrid>(std::move(w.grid)), w.start, w.goal, "w"});
  }
  return queries;
}

std::vector<double> lengthsOf(const plugin::GridBenchmarkResult& r, const std::string& planner) {
  std::vector<double> out;
  for (const plugin::RunRecord& run : r.runs)
    if (run.planner == planner) out.push_back(run.length);
  return out;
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
  EXPECT_NEAR(r.summaries[1].p95Ratio, 1.0, 1e-5);  // lengths pass through the log with 6 significant digits
  // The searches' expansions come through the log's PlannerData properties; RRTConnect records none.
  EXPECT_TRUE(std::isnan(r.summaries[0].meanExpansions));
  EXPECT_GT(r.summaries[1].meanExpansions, 0.0);
  EXPECT_TRUE(std::isnan(r.summaries[1].meanScoredExpansions));  // only a rollout planner's fallback scores
  for (const auto& run : r.runs) {
    if (run.planner == "GridAStar") {
      EXPECT_GE(run.expansions, 1.0);
    }
  }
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
  // Every run carries the planner's own solve time beside OMPL's time.
  EXPECT_EQ(countRows(db, "SELECT COUNT(*) FROM runs WHERE solve_time > 0"), 18);
  for (const auto& run : r.runs) EXPECT_GT(run.solveTime, 0.0) << run.planner;
  for (const auto& s : r.summaries) EXPECT_GT(s.medianSolveTime, 0.0) << s.planner;
  // The wrapped planners' parameters reach the log: RRTConnect's range is among its settings.
  EXPECT_EQ(countRows(db,
                      "SELECT COUNT(*) FROM plannerConfigs WHERE name = 'geometric_RRTConnect' AND "
                      "settings LIKE '%range%'"),
            1);
}

TEST(GridBenchmark, TheSameSamplingSeedRepeatsTheSampledRuns) {
  plugin::GridBenchmarkConfig c;
  c.queries = paperWorlds(4);
  c.planners = {"RRTConnect", "RRT"};
  c.runsPerQuery = 2;
  c.timeLimit = 5.0;  // both stop at their first solution, long before
  c.samplingSeed = 7;
  const plugin::GridBenchmarkResult a = plugin::runGridBenchmark(c);
  const plugin::GridBenchmarkResult b = plugin::runGridBenchmark(c);
  c.samplingSeed = 8;
  const plugin::GridBenchmarkResult other = plugin::runGridBenchmark(c);
  for (const std::string planner : {"RRTConnect", "RRT"}) {
    const std::vector<double> la = lengthsOf(a, planner), lb = lengthsOf(b, planner),
                              lo = lengthsOf(other, planner);
    ASSERT_EQ(la.size(), 8u);
    EXPECT_EQ(la, lb) << planner;  // bit for bit: the same samples, in the same order
    EXPECT_NE(la, lo) << planner;
    // The two runs of one query draw different samples: the sequence goes on between runs.
    EXPECT_NE(la[0], la[1]) << planner;
  }
}

TEST(GridBenchmark, FirstSolutionModeStopsRRTstarAtItsFirstSolution) {
  TempDir dir;
  plugin::GridBenchmarkConfig c;
  c.queries = paperWorlds(3);
  c.planners = {"RRTstar"};
  c.timeLimit = 30.0;  // without the mode each run would take all of it
  c.samplingSeed = 11;
  c.firstSolution = true;
  c.logFile = dir.file("first.log");
  const plugin::GridBenchmarkResult a = plugin::runGridBenchmark(c);
  const plugin::GridBenchmarkResult b = plugin::runGridBenchmark(c);
  // Stopped by its first solution, not by the clock: the same seed gives the same paths.
  EXPECT_EQ(lengthsOf(a, "RRTstar"), lengthsOf(b, "RRTstar"));
  EXPECT_EQ(a.summaries[0].successes, 3u);
  const std::string db = dir.file("first.db");
  plugin::writeBenchmarkDatabase(c.logFile, db);
  EXPECT_EQ(countRows(db, "SELECT first_solution FROM experiments"), 1);
  EXPECT_EQ(countRows(db, "SELECT sampling_seed FROM experiments"), 11);
}

TEST(GridBenchmark, TheDatabaseNamesTheExperimentTheVersionAndEveryQuery) {
  TempDir dir;
  plugin::GridBenchmarkConfig c;
  c.queries = paperWorlds(2);
  c.queries[0].id = 10;  // a shard's queries keep their numbers in the map set
  c.queries[1].id = 13;
  c.planners = {"GridAStar"};
  c.runsPerQuery = 2;
  c.experimentName = plugin::experimentNameFor("2 paper worlds: seed 4 (complex)");
  c.experimentProperties = {{"shard INTEGER", "1"}, {"shards INTEGER", "3"}};
  c.logFile = dir.file("named.log");
  std::vector<plugin::BenchmarkProgress> seen;
  c.onRun = [&](const plugin::BenchmarkProgress& p) { seen.push_back(p); };
  const plugin::GridBenchmarkResult r = plugin::runGridBenchmark(c);
  ASSERT_EQ(r.runs.size(), 4u);
  EXPECT_EQ(r.runs[2].query, 1u);  // the result indexes the config's queries
  ASSERT_EQ(seen.size(), 4u);
  EXPECT_EQ(seen[2].runsDone, 3u);
  EXPECT_EQ(seen[2].runsTotal, 4u);
  EXPECT_EQ(seen[2].queriesDone, 1u);  // the third run is the first of the second query
  EXPECT_EQ(seen[3].queriesDone, 2u);
  EXPECT_EQ(seen[3].queries, 2u);
  EXPECT_EQ(seen[3].planner, "GridAStar");

  std::ifstream log(c.logFile);
  std::string line1, line2;
  std::getline(log, line1);
  std::getline(log, line2);
  EXPECT_EQ(line1, "OMPL version " + plugin::omplVersion());
  EXPECT_EQ(line2, "Experiment 2_paper_worlds_seed_4_complex");
  const std::string db = dir.file("named.db");
  plugin::writeBenchmarkDatabase(c.logFile, db);
  EXPECT_EQ(textOf(db, "SELECT name FROM experiments"), "2_paper_worlds_seed_4_complex");
  EXPECT_EQ(textOf(db, "SELECT version FROM experiments"), "OMPL " + plugin::omplVersion());
  EXPECT_EQ(textOf(db, "SELECT group_concat(query) FROM (SELECT query FROM runs ORDER BY id)"),
            "10,10,13,13");
  EXPECT_EQ(countRows(db, "SELECT shard FROM experiments"), 1);
  EXPECT_EQ(countRows(db, "SELECT shards FROM experiments"), 3);
  EXPECT_EQ(countRows(db, "SELECT queries FROM experiments"), 2);
  EXPECT_EQ(countRows(db, "SELECT first_solution FROM experiments"), 0);
}

TEST(GridBenchmark, OmplVersionIsTheHeadersVersion) {
  EXPECT_EQ(plugin::omplVersion(), std::to_string(OMPL_MAJOR_VERSION) + "." +
                                       std::to_string(OMPL_MINOR_VERSION) + "." +
                                       std::to_string(OMPL_PATCH_VERSION));
}

TEST(GridBenchmark, ExperimentNamesSurviveTheLogParser) {
  EXPECT_EQ(plugin::experimentNameFor("geb079.bt: 20 random pairs, seed 1"),
            "geb079.bt_20_random_pairs_seed_1");
  EXPECT_EQ(plugin::experimentNameFor("1000 random 20x20 worlds, 75 obstacles, seed 101"),
            "1000_random_20x20_worlds_75_obstacles_seed_101");
  EXPECT_EQ(plugin::experimentNameFor("  \"rooms\" + mazes_ (32x32)  "), "rooms_+_mazes_32x32");
  EXPECT_EQ(plugin::experimentNameFor(" :; "), "ompl_dqn");
  plugin::GridBenchmarkConfig c;
  c.queries.push_back({std::make_shared<maps::OccupancyGrid>(5, 5), {0, 0}, {4, 4}, "a"});
  c.planners = {"GridAStar"};
  EXPECT_NO_THROW(c.validate());
  for (const std::string bad : {"two words", "", "say\"what", "tab\there"}) {
    c.experimentName = bad;
    EXPECT_THROW(c.validate(), std::invalid_argument) << bad;
  }
  c.experimentName = "ok";
  for (const std::string bad : {"shard", "Shard INTEGER", "two words INTEGER", "shard TEXT", " INTEGER"}) {
    c.experimentProperties = {{bad, "1"}};
    EXPECT_THROW(c.validate(), std::invalid_argument) << bad;
  }
  c.experimentProperties = {{"shard INTEGER", "1\n2"}};
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c.experimentProperties = {{"map_set_queries INTEGER", "12"}};
  EXPECT_NO_THROW(c.validate());
}

TEST(GridBenchmark, ProgressLineCountsRunsAndQueries) {
  plugin::BenchmarkProgress p;
  p.runsDone = 250;
  p.runsTotal = 1000;
  p.planner = "RRTConnect";
  p.plannerIndex = 1;
  p.planners = 4;
  p.queriesDone = 50;
  p.queries = 250;
  p.elapsed = 10.0;
  EXPECT_DOUBLE_EQ(p.eta(), 30.0);
  EXPECT_EQ(
      plugin::progressLine(p),
      "benchmark: 250 of 1000 runs, RRTConnect (planner 2 of 4) at query 50 of 250, 10 s elapsed, ETA 30 s");
  p.runsDone = 1000;
  p.queriesDone = 250;
  p.elapsed = 41.6;
  EXPECT_EQ(p.eta(), 0.0);
  EXPECT_EQ(plugin::progressLine(p),
            "benchmark: 1000 of 1000 runs, RRTConnect (planner 2 of 4) at query 250 of 250, 42 s elapsed");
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

TEST(GridBenchmark, DirectionOctantsAreTheCompassSectors) {
  const maps::Cell o{10, 10};
  const std::vector<std::pair<maps::Cell, int>> cases{
      {{15, 10}, 0}, {{15, 15}, 1}, {{10, 15}, 2}, {{5, 15}, 3},  {{5, 10}, 4},  {{5, 5}, 5},
      {{10, 5}, 6},  {{15, 5}, 7},  {{15, 12}, 0}, {{15, 13}, 1}, {{12, 15}, 2}, {{8, 5}, 6}};
  for (const auto& [goal, octant] : cases)
    EXPECT_EQ(plugin::directionOctant(o, goal), octant) << goal.x << "," << goal.y;
  EXPECT_EQ(plugin::directionOctant(o, o), -1);
  EXPECT_EQ(plugin::octantNames()[0], "E");
  EXPECT_EQ(plugin::octantNames()[2], "N");
  EXPECT_EQ(plugin::octantNames()[7], "SE");
}

TEST(GridBenchmark, DirectionBalanceCountsSuccessPerOctantWithSpreadAndDeviation) {
  auto grid = std::make_shared<maps::OccupancyGrid>(9, 9);
  const std::vector<plugin::GridQuery> queries{
      {grid, {4, 4}, {8, 4}, "east"}, {grid, {4, 4}, {4, 8}, "north"}, {grid, {4, 4}, {4, 4}, "here"}};
  std::vector<plugin::RunRecord> runs;
  const auto add = [&](std::size_t q, bool ok) {
    plugin::RunRecord r;
    r.planner = "P";
    r.query = q;
    r.success = ok;
    runs.push_back(r);
  };
  add(0, true);
  add(0, false);
  add(0, true);
  add(0, false);  // east: 2 of 4
  add(1, true);   // north: 1 of 1
  add(2, true);   // start == goal: no octant
  const auto b = plugin::directionBalance(runs, queries, {"P"});
  ASSERT_EQ(b.size(), 1u);
  EXPECT_EQ(b[0].runs[0], 4u);
  EXPECT_EQ(b[0].success[0], 2u);
  EXPECT_EQ(b[0].runs[2], 1u);
  EXPECT_EQ(b[0].runs[1] + b[0].runs[3] + b[0].runs[4] + b[0].runs[5] + b[0].runs[6] + b[0].runs[7], 0u);
  EXPECT_DOUBLE_EQ(b[0].rate()[0], 50.0);
  EXPECT_TRUE(std::isnan(b[0].rate()[1]));
  EXPECT_DOUBLE_EQ(b[0].spread(), 50.0);        // 100 - 50
  EXPECT_DOUBLE_EQ(b[0].maxDeviation(), 25.0);  // mean 75
  const std::string md = plugin::directionMarkdown("T", b);
  EXPECT_NE(md.find("| P | 50.0 % | – | 100.0 % | – | – | – | – | – | 50.0 | 25.0 |"), std::string::npos)
      << md;
}

TEST(GridBenchmark, GroupSummariesSplitRunsByFamilyWithPercentileAndReferenceExpansions) {
  auto grid = std::make_shared<maps::OccupancyGrid>(9, 9);
  std::vector<plugin::GridQuery> queries;
  for (int i = 0; i < 20; ++i) queries.push_back({grid, {0, 0}, {8, 8}, "a", "alpha"});
  queries.push_back({grid, {0, 0}, {8, 8}, "b", "beta"});
  std::vector<plugin::RunRecord> runs;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    plugin::RunRecord r;
    r.planner = "P";
    r.query = q;
    r.solved = r.strictlyCorrect = r.success = true;
    r.optimal = 10.0;
    r.length = 10.0 + static_cast<double>(q);  // ratios 1.0, 1.1, ..., 2.9 on alpha; 3.0 on beta
    r.expansions = q == 3 ? 30.0 : 0.0;
    r.scoredExpansions = q == 3 ? 5.0 : 0.0;
    r.fallbackUsed = q == 3;
    runs.push_back(r);
    r.planner = "GridAStar";
    r.length = 10.0;
    r.expansions = 7.0;
    r.scoredExpansions = std::numeric_limits<double>::quiet_NaN();
    r.fallbackUsed = false;
    runs.push_back(r);
  }
  const auto groups = plugin::summarizeGroups(runs, queries, {"P", "GridAStar"});
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].group, "alpha");
  EXPECT_EQ(groups[0].queries, 20u);
  EXPECT_EQ(groups[0].summaries[0].runs, 20u);
  EXPECT_NEAR(groups[0].summaries[0].medianRatio, 1.95, 1e-12);  // (1.9 + 2.0) / 2
  EXPECT_NEAR(groups[0].summaries[0].p95Ratio, 2.8, 1e-12);      // the 19th of 20 (nearest rank)
  EXPECT_EQ(groups[0].summaries[0].fallbackRuns, 1u);
  EXPECT_DOUBLE_EQ(groups[0].summaries[0].meanExpansions, 1.5);         // 30 / 20
  EXPECT_DOUBLE_EQ(groups[0].summaries[0].meanScoredExpansions, 0.25);  // 5 / 20
  EXPECT_DOUBLE_EQ(groups[0].summaries[1].meanExpansions, 7.0);
  EXPECT_TRUE(std::isnan(groups[0].summaries[1].meanScoredExpansions));
  EXPECT_EQ(groups[1].group, "beta");
  EXPECT_NEAR(groups[1].summaries[0].medianRatio, 3.0, 1e-12);
  const std::string md = plugin::groupMarkdown("T", groups);
  EXPECT_NE(md.find("| alpha | 20 | P | 100.0 % | 1.950 | 2.800 | 1 | 1.5 | 0.2 | 7.0 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| beta | 1 | P | 100.0 % | 3.000 | 3.000 | 0 | 0.0 | 0.0 | 7.0 |"), std::string::npos)
      << md;
  EXPECT_NE(md.find("| beta | 1 | GridAStar | 100.0 % | 1.000 | 1.000 | 0 | 7.0 | – | 7.0 |"),
            std::string::npos)
      << md;
}
