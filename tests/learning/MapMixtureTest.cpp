#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../maps/TempDir.h"
#include "ompl_dqn/learning/EpisodeSource.h"
#include "ompl_dqn/learning/Evaluation.h"
#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/MapMixture.h"
#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/learning/Rollout.h"
#include "ompl_dqn/learning/Trainer.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/GridSearch.h"
#include "ompl_dqn/maps/MapFamilies.h"
#include "ompl_dqn/maps/OctoMapProjection.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

namespace {

TrainerConfig general(const TempDir& dir, const std::string& name) {
  TrainerConfig c;
  c.maps.mapSet = "general";
  c.fixedCorners = false;
  c.maps.maxSide = 32;
  c.maps.familyPool = 12;
  c.episodes = 40;
  c.bufferCapacity = 2000;
  c.batchSize = 16;
  c.warmup = 100;
  c.agent.hidden = {32, 32};
  c.epsilon.decaySteps = 500;
  c.evalEvery = 20;
  c.evalMaps = 24;
  c.checkpointEvery = 0;
  c.output = dir.file(name);
  return c;
}

bool sameCells(const maps::OccupancyGrid& a, const maps::OccupancyGrid& b) {
  return a.width() == b.width() && a.height() == b.height() && a.cells() == b.cells();
}

std::vector<std::string> csvLines(const std::string& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream s(line);
  for (std::string f; std::getline(s, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

TEST(MapMixture, GeneralPoolIsReadBackThroughTheOctoMapPathAndEqualsTheGeneratedMaps) {
  TempDir dir;
  const TrainerConfig c = general(dir, "pool.model");
  const EpisodeSource source(c);
  const MapMixture mixture(c.maps);
  maps::Rng rng = poolEngine(c.seed);
  maps::OctoMapProjection band;
  band.zmin = 0.0;
  band.zmax = 1.0;
  std::set<std::string> families;
  for (int i = 0; i < c.maps.familyPool; ++i) {
    const MixtureMap drawn = mixture.drawGenerated(rng);
    families.insert(drawn.family);
    char name[64];
    std::snprintf(name, sizeof name, "%s_%05d.bt", drawn.family.c_str(), i);
    const std::string file = c.output + ".maps/" + name;
    ASSERT_TRUE(std::filesystem::exists(file)) << file;
    EXPECT_TRUE(sameCells(maps::readOctoMap(file, band), *drawn.grid)) << file;
    if (drawn.family != "geb079") {
      EXPECT_GE(drawn.grid->width(), maps::kMinFamilySide);
      EXPECT_LE(drawn.grid->width(), c.maps.maxSide);
      EXPECT_GE(drawn.grid->height(), maps::kMinFamilySide);
      EXPECT_LE(drawn.grid->height(), c.maps.maxSide);
    }
  }
  EXPECT_GE(families.size(), 3u);
  EXPECT_NE(source.summary().find("12 generated maps"), std::string::npos) << source.summary();
}

TEST(MapMixture, SameSeedSamePoolAndValidationQueriesOtherSeedOthers) {
  TempDir dir;
  const TrainerConfig c = general(dir, "seed.model");
  const MapMixture mixture(c.maps);
  const auto a = validationQueries(mixture, 60, 4242), b = validationQueries(mixture, 60, 4242),
             other = validationQueries(mixture, 60, 4243);
  ASSERT_EQ(a.size(), 60u);
  ASSERT_EQ(b.size(), 60u);
  int differ = 0;
  std::set<std::string> families;
  maps::GridSearch search;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(sameCells(*a[i].grid, *b[i].grid));
    EXPECT_EQ(a[i].start, b[i].start);
    EXPECT_EQ(a[i].goal, b[i].goal);
    EXPECT_EQ(a[i].family, b[i].family);
    differ += !sameCells(*a[i].grid, *other[i].grid) || a[i].start != other[i].start;
    families.insert(a[i].family);
    EXPECT_NE(a[i].start, a[i].goal);
    EXPECT_TRUE(search.astar(*a[i].grid, a[i].start, a[i].goal).solved());
  }
  EXPECT_GE(differ, 55);
  for (maps::MapFamily f : maps::allMapFamilies()) EXPECT_EQ(families.count(maps::mapFamilyName(f)), 1u);
  maps::Rng r1 = poolEngine(7), r2 = poolEngine(7);
  for (int i = 0; i < 10; ++i)
    EXPECT_TRUE(sameCells(*mixture.drawGenerated(r1).grid, *mixture.drawGenerated(r2).grid));
}

TEST(MapMixture, TransformGridMovesEveryCellAsTheSymmetryMovesOffsets) {
  maps::OccupancyGrid g(3, 2);
  g.set(1, 0, maps::CellState::Occupied);
  for (int s = 0; s < kSymmetries; ++s) {
    const maps::OccupancyGrid t = transformGrid(g, s);
    ASSERT_EQ(t.width(), (s & 4) ? 2 : 3);
    ASSERT_EQ(t.count(maps::CellState::Occupied), 1u);
    // The offset from cell (0, 0) to (1, 0), transformed, joins their images.
    const int x0 = (s & 1) ? 2 : 0, y0 = (s & 2) ? 1 : 0;
    const Offset o = applySymmetry(s, 1, 0);
    const maps::Cell origin = (s & 4) ? maps::Cell{y0, x0} : maps::Cell{x0, y0};
    EXPECT_EQ(t.at(origin.x + o.x, origin.y + o.y), maps::CellState::Occupied) << "symmetry " << s;
  }
}

TEST(MapMixture, GreedyWorldActionIsEquivariantInTheCanonicalFrame) {
  // On each of the 8 transforms of a map and query (goal off the octant borders), the greedy move is the
  // transformed move: greedyWorldAction maps the canonical argmax back through the frame's symmetry.
  EncoderConfig e;
  e.canonicalFrame = true;
  const ObservationEncoder encoder(e);
  AgentConfig a;
  a.hidden = {16};
  std::mt19937_64 rng(3);
  const DqnAgent agent(encoder.size(), a, rng);
  maps::Rng mapRng(11);
  maps::MapFamilyOptions o;
  o.width = 20;
  o.height = 17;
  const maps::OccupancyGrid grid = maps::generateMapFamily(maps::MapFamily::Random, o, mapRng);
  std::vector<float> obs(static_cast<std::size_t>(encoder.size()));
  int checked = 0;
  for (int y = 0; y < grid.height(); y += 3)
    for (int x = 0; x < grid.width(); x += 2) {
      const maps::Cell cell{x, y},
          goal{x + 5 < grid.width() ? x + 5 : x - 5, y + 2 < grid.height() ? y + 2 : y - 2};
      if (!grid.isFree(cell) || !grid.isFree(goal)) continue;
      const std::vector<std::uint16_t> visits(grid.size(), 0);
      const int base = greedyWorldAction(agent, encoder, grid, cell, goal, visits, obs.data());
      for (int s = 0; s < kSymmetries; ++s) {
        const maps::OccupancyGrid t = transformGrid(grid, s);
        const auto map = [&](maps::Cell c) {
          const int u = (s & 1) ? grid.width() - 1 - c.x : c.x, v = (s & 2) ? grid.height() - 1 - c.y : c.y;
          return (s & 4) ? maps::Cell{v, u} : maps::Cell{u, v};
        };
        EXPECT_EQ(greedyWorldAction(agent, encoder, t, map(cell), map(goal), visits, obs.data()),
                  applySymmetryToAction(s, base))
            << "cell " << x << "," << y << " symmetry " << s;
        ++checked;
      }
    }
  EXPECT_GT(checked, 100);
}

TEST(MapMixture, BadUserFilesAreNamedBeforeThePoolIsWritten) {
  TempDir dir;
  TrainerConfig c = general(dir, "bad.model");
  const std::string walled = dir.write("walled.map", "type octile\nheight 3\nwidth 3\nmap\n@@@\n@.@\n@@@\n");
  const std::string corrupt = dir.write("corrupt.bt", "not an octree");
  const std::string tiny = dir.write("tiny.map", "type octile\nheight 1\nwidth 5\nmap\n.....\n");
  for (const std::string& file : {dir.file("missing.yaml"), corrupt, walled, tiny}) {
    c.maps.userFiles = {file};
    c.maps.userShare = 0.5;
    try {
      Trainer t(c);
      ADD_FAILURE() << file << " was accepted";
    } catch (const maps::MapError& e) {
      EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(c.output + ".maps")) << file;
  }
}

TEST(MapMixture, ShortGeneralRunLogsEveryFamilyInTheUnitIntervalAndASingleUserFileTrains) {
  TempDir dir;
  TrainerConfig c = general(dir, "run.model");
  c.maps.userFiles = {
      dir.write("room.map", "type octile\nheight 4\nwidth 6\nmap\n......\n.@@...\n......\n......\n")};
  c.maps.userShare = 0.5;
  Trainer t(c);
  t.run();
  EXPECT_NE(t.mapsSummary().find("room.map: 6 x 4 cells"), std::string::npos) << t.mapsSummary();
  const std::vector<std::string> lines = csvLines(c.output + ".csv");
  ASSERT_EQ(lines.size(), 41u);
  const std::vector<std::string> header = split(lines[0]);
  std::vector<std::string> expected = {"eval_random", "eval_rooms", "eval_mazes", "eval_corridors",
                                       "eval_offices"};
  const MapMixture mixture(c.maps);
  if (mixture.hasGeb079()) expected.push_back("eval_geb079");
  expected.push_back("eval_user");
  ASSERT_EQ(header.size(), 10 + expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) EXPECT_EQ(header[10 + k], expected[k]);
  int evaluated = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> f = split(lines[i]);
    ASSERT_EQ(f.size(), header.size()) << lines[i];
    if (f[8].empty()) continue;
    ++evaluated;
    for (std::size_t k = 10; k < f.size(); ++k) {
      if (f[k].empty()) continue;  // no query of that family among the 24
      const double v = std::stod(f[k]);
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, 1.0);
    }
  }
  EXPECT_EQ(evaluated, 2);
  const Model m = loadModel(c.output);
  EXPECT_EQ(m.metadata.at("map_set"), "general");
  EXPECT_EQ(m.metadata.at("user_maps"), c.maps.userFiles[0]);
}

TEST(MapMixture, AResumedGeneralRunKeepsTheEarlierFamilyColumns) {
  TempDir dir;
  const auto evalColumns = [](const std::string& csv) {
    std::vector<std::string> out;
    for (const std::string& line : csvLines(csv)) {
      const std::vector<std::string> f = split(line);
      std::string tail;
      for (std::size_t k = 8; k < f.size(); ++k) tail += f[k] + ",";
      out.push_back(tail);
    }
    return out;
  };
  TrainerConfig whole = general(dir, "whole.model");
  Trainer(whole).run();
  const TrainerConfig parts = general(dir, "parts.model");
  {
    Trainer first(parts);
    std::atomic<bool> stop{false};
    first.run(&stop, [&](const EpisodeLog& row, const TrainerConfig&) {
      if (row.episode == 25) stop = true;  // after the evaluation of episode 20
    });
  }
  Trainer resumed(parts);
  resumed.resume();
  resumed.run();
  const std::vector<std::string> a = evalColumns(whole.output + ".csv"),
                                 b = evalColumns(parts.output + ".csv");
  ASSERT_EQ(a.size(), 41u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a[20].find("0."), std::string::npos) << a[20];  // episode 20 was evaluated
}

TEST(MapMixture, AShortGeneralRunBeatsTheUntrainedNetworkOnUnseenQueries) {
  // The canonical frame and the margin loss on a small mixture (sides up to 24, 40 maps), without the
  // window prior (with it the untrained network already plans as GridWindow does, and 400 episodes do not
  // move it): 400 episodes lift plain greedy success on 200 unseen mixture queries (seed 777, never a
  // training or validation seed) above the same network untrained. Measured: untrained 0.015, trained 0.465;
  // the margin asserted is 0.25.
  TempDir dir;
  TrainerConfig c = general(dir, "short.model");
  c.encoder.windowPrior = false;
  c.maps.maxSide = 24;
  c.maps.familyPool = 40;
  c.episodes = 400;
  c.evalEvery = 0;
  Trainer t(c);
  t.run();
  const ObservationEncoder enc(c.encoder);
  std::mt19937_64 rng(c.seed);
  const DqnAgent untrained(enc.size(), c.agent, rng, enc.config().priorOffset());
  const MapMixture mixture(c.maps);
  const std::vector<ValidationQuery> queries = validationQueries(mixture, 200, 777);
  const std::vector<std::string> families = mixture.families();
  const double before = evaluateGreedy(untrained, enc, queries, families, c.mdp).success;
  const double after = evaluateGreedy(t.agent(), enc, queries, families, c.mdp).success;
  RecordProperty("untrained", std::to_string(before));
  RecordProperty("trained", std::to_string(after));
  std::cout << "plain greedy success on 200 unseen mixture queries: untrained " << before << ", trained "
            << after << "\n";
  EXPECT_GE(after - before, 0.25);
}

TEST(MapMixture, TheSafeguardedEvaluationIsThePlannersRolloutOnEveryQuery) {
  // --eval-safeguards: each validation query is rolled out as DQNPlanner rolls it out (Rollout.h with its
  // default safeguards and the policy's tie frame), per family too; no rollout collides, every miss is a
  // truncation. An untrained network without the window prior collides at once plain greedy, and the
  // masking lets it reach some goals: the flag changes what is measured.
  TempDir dir;
  TrainerConfig c = general(dir, "unused.model");
  c.encoder.windowPrior = false;
  const MapMixture mixture(c.maps);
  const std::vector<ValidationQuery> queries = validationQueries(mixture, 80, 31);
  const std::vector<std::string> families = mixture.families();
  const ObservationEncoder enc(c.encoder);
  std::mt19937_64 rng(5);
  const DqnAgent agent(enc.size(), c.agent, rng, enc.config().priorOffset());
  const Evaluation safe = evaluateGreedy(agent, enc, queries, families, c.mdp, true);
  const Evaluation plain = evaluateGreedy(agent, enc, queries, families, c.mdp, false);
  const Policy policy(agent.online(), enc.config());
  RolloutOptions options;
  options.tieFrame = policy.tieFrame();
  std::vector<double> reached(families.size(), 0.0), asked(families.size(), 0.0);
  double total = 0.0;
  for (const ValidationQuery& q : queries) {
    const bool r = rollout(*q.grid, q.start, q.goal, policy.scorer(), options).reached;
    const auto f =
        static_cast<std::size_t>(std::find(families.begin(), families.end(), q.family) - families.begin());
    ASSERT_LT(f, families.size()) << q.family;
    asked[f] += 1.0;
    reached[f] += r;
    total += r;
  }
  EXPECT_DOUBLE_EQ(safe.success, total / static_cast<double>(queries.size()));
  ASSERT_EQ(safe.familySuccess.size(), families.size());
  for (std::size_t f = 0; f < families.size(); ++f) {
    if (asked[f] == 0.0) {
      EXPECT_TRUE(std::isnan(safe.familySuccess[f])) << families[f];
    } else {
      EXPECT_DOUBLE_EQ(safe.familySuccess[f], reached[f] / asked[f]) << families[f];
    }
  }
  EXPECT_EQ(safe.collision, 0.0);
  EXPECT_DOUBLE_EQ(safe.truncated, 1.0 - safe.success);
  EXPECT_GT(safe.success, plain.success + 0.1);
  EXPECT_GT(plain.collision, 0.5);
}

TEST(MapMixture, TheTrainerEvaluatesWithTheSafeguardsWhenAsked) {
  // A short general run evaluated every 20 episodes on 30 validation queries, without the window prior (so
  // that plain greedy collides): with --eval-safeguards no evaluation collides, and the last one (at the last
  // episode) is evaluateGreedy with the safeguards of the final network on the run's validation queries.
  for (const bool safeguards : {true, false}) {
    TempDir dir;
    TrainerConfig c = general(dir, "s.model");
    c.encoder.windowPrior = false;
    c.evalEvery = 20;
    c.evalMaps = 30;
    c.evalSafeguards = safeguards;
    Trainer t(c);
    t.run();
    double collided = 0.0, last = -1.0;
    for (const EpisodeLog& row : t.log())
      if (row.episode % c.evalEvery == 0) {
        collided += row.evalCollision;
        last = row.evalSuccess;
      }
    const MapMixture mixture(c.maps);
    const ObservationEncoder enc(c.encoder);
    const Evaluation e = evaluateGreedy(t.agent(), enc, validationQueries(mixture, c.evalMaps, c.evalSeed),
                                        mixture.families(), c.mdp, safeguards);
    EXPECT_DOUBLE_EQ(last, e.success) << safeguards;
    if (safeguards) {
      EXPECT_EQ(collided, 0.0);
    } else {
      EXPECT_GT(collided, 0.0);
    }
  }
}

// --refine-max 3 on sides up to 48: every family map is a map of sides in [16, 48 / k] at k x k cells a
// cell (its sides divisible by k, each block one state, the resolution / k), within 48 a side; all of k = 1,
// 2, 3 are drawn. (geb079's crops are cut from the refined scan at any offset and turned, so their blocks
// need not align with the crop: they are not checked here.)
TEST(MapMixture, RefineMaxDrawsEachMapAtKByKCellsACellWithinMaxSide) {
  TrainingMaps m;
  m.mapSet = "general";
  m.maxSide = 48;
  m.maxRefine = 3;
  const MapMixture mixture(m);
  maps::Rng rng(11);
  const auto blocksOf = [](const maps::OccupancyGrid& g, int k) {
    if (g.width() % k != 0 || g.height() % k != 0) return false;
    for (int y = 0; y < g.height(); ++y)
      for (int x = 0; x < g.width(); ++x)
        if (g.at(x, y) != g.at(x - x % k, y - y % k)) return false;
    return true;
  };
  std::set<int> seen;
  for (int i = 0; i < 120; ++i) {
    const MixtureMap d = mixture.drawGenerated(rng);
    const maps::OccupancyGrid& g = *d.grid;
    if (d.family == "geb079") continue;
    EXPECT_LE(std::max(g.width(), g.height()), 48) << d.family;
    int k = 3;
    while (k > 1 && !blocksOf(g, k)) --k;
    EXPECT_GE(std::min(g.width(), g.height()), 16 * k) << d.family;
    EXPECT_DOUBLE_EQ(g.resolution() * k, 1.0) << d.family << " k " << k;
    seen.insert(k);
  }
  EXPECT_EQ(seen, (std::set<int>{1, 2, 3}));
}
