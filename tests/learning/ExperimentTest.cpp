#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/learning/ExperimentReport.h"
#include "ompl_dqn/learning/ExperimentSchedule.h"
#include "ompl_dqn/learning/TrainerConfig.h"
#include "ompl_dqn/maps/GridSearch.h"

using namespace ompl_dqn;
using namespace ompl_dqn::learning;

TEST(MeanInterval, StudentTIntervalByHand) {
  // Mean 3, sample sd sqrt(2.5), t(4; 0.975) = 2.7764451: half width 2.7764451 * 1.5811388 / sqrt(5).
  const Interval r = meanInterval({1, 2, 3, 4, 5});
  EXPECT_EQ(r.n, 5);
  EXPECT_DOUBLE_EQ(r.mean, 3.0);
  EXPECT_NEAR(r.low, 3.0 - 1.9632432, 1e-6);
  EXPECT_NEAR(r.high, 3.0 + 1.9632432, 1e-6);
}

TEST(MeanInterval, OneSampleNoSamplesAndNaNs) {
  const Interval one = meanInterval({0.7, NAN});
  EXPECT_EQ(one.n, 1);
  EXPECT_DOUBLE_EQ(one.low, 0.7);
  EXPECT_DOUBLE_EQ(one.high, 0.7);
  EXPECT_TRUE(std::isnan(meanInterval({}).mean));
  EXPECT_THROW(meanInterval({1, 2}, 1.0), std::invalid_argument);
}

TEST(PolicyOutcome, RateAndMedian) {
  PolicyOutcome o;
  o.maps = 4;
  o.successes = 3;
  o.lengthRatios = {1.2, 1.0, 1.1};
  EXPECT_DOUBLE_EQ(o.successRate(), 0.75);
  EXPECT_DOUBLE_EQ(o.medianLengthRatio(), 1.1);
  o.lengthRatios = {4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(o.medianLengthRatio(), 2.5);
  EXPECT_TRUE(std::isnan(PolicyOutcome{}.medianLengthRatio()));
}

TEST(PathLength, StraightAndDiagonalSteps) {
  EXPECT_DOUBLE_EQ(pathLength({{0, 0}, {1, 1}, {1, 2}, {1, 3}}), std::sqrt(2.0) + 2.0);
  EXPECT_DOUBLE_EQ(pathLength({{3, 3}}), 0.0);
}

TEST(ProtocolMaps, SolvableCornerWorldsFromTheirSeed) {
  const auto a = protocolMaps(75, 5, 42), b = protocolMaps(75, 5, 42), c = protocolMaps(75, 5, 43);
  ASSERT_EQ(a.size(), 5u);
  maps::GridSearch search;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].grid.cells(), b[i].grid.cells());
    EXPECT_EQ(a[i].start, (maps::Cell{0, 19}));
    EXPECT_EQ(a[i].goal, (maps::Cell{19, 0}));
    EXPECT_TRUE(search.astar(a[i].grid, a[i].start, a[i].goal).solved());
    std::size_t blocked = 0;
    for (auto s : a[i].grid.cells()) blocked += s == maps::CellState::Occupied;
    EXPECT_EQ(blocked, 75u);
  }
  EXPECT_NE(a[0].grid.cells(), c[0].grid.cells());
}

TEST(EvaluatePolicy, GreedyOnAnEmptyWorldIsOptimal) {
  const auto worlds = protocolMaps(0, 2, 1);
  std::vector<std::vector<maps::Cell>> paths;
  const PolicyOutcome o = evaluatePolicy(worlds, greedyDistanceScores, plainGreedy(), &paths);
  EXPECT_EQ(o.maps, 2);
  EXPECT_EQ(o.successes, 2);
  ASSERT_EQ(o.lengthRatios.size(), 2u);
  EXPECT_NEAR(o.lengthRatios[0], 1.0, 1e-12);  // 19 diagonal steps
  ASSERT_EQ(paths.size(), 2u);
  EXPECT_EQ(paths[0].size(), 20u);
}

TEST(EvaluatePolicy, SafeguardsDifferFromPlainGreedy) {
  // A wall between start and goal with a gap: plain greedy walks into it, the safeguards go around.
  maps::OccupancyGrid g(5, 5, 1.0);
  for (int y = 1; y < 5; ++y) g.set({2, y}, maps::CellState::Occupied);
  const std::vector<maps::RandomWorld> w{{g, {0, 4}, {4, 4}, 1}};
  EXPECT_EQ(evaluatePolicy(w, greedyDistanceScores, plainGreedy()).successes, 0);
  EXPECT_EQ(evaluatePolicy(w, greedyDistanceScores, plannerSafeguards()).successes, 1);
}

namespace {
std::vector<EpisodeLog> lossLog() {
  std::vector<EpisodeLog> log(1000);
  for (int i = 0; i < 1000; ++i) {
    log[i].episode = i + 1;
    log[i].meanLoss = i < 500 ? 1.0 : 0.1;
  }
  return log;
}
}  // namespace

TEST(Convergence, LossCriterionIsTheFirstEpisodeWhoseWindowStaysInTheBand) {
  // Final level 0.1; a 10-episode window holds no 1.0 from episode 510 on.
  EXPECT_EQ(lossConvergenceEpisode(lossLog(), 10, 0.25), 510);
  std::vector<EpisodeLog> log = lossLog();
  log[799].meanLoss = 5.0;  // a late spike leaves the band until it leaves the window
  EXPECT_EQ(lossConvergenceEpisode(log, 10, 0.25), 810);
  EXPECT_EQ(lossConvergenceEpisode({}, 10, 0.25), 0);
}

TEST(Convergence, EvaluationThresholds) {
  std::vector<EpisodeLog> log(5);
  const double s[5] = {0.5, 0.8, 0.6, 0.75, 0.9};
  for (int i = 0; i < 5; ++i) log[i].episode = 100 * (i + 1), log[i].evalSuccess = s[i];
  EXPECT_EQ(firstEvaluationAtLeast(log, 0.7), 200);
  EXPECT_EQ(evaluationStaysAtLeast(log, 0.7), 400);
  EXPECT_EQ(firstEvaluationAtLeast(log, 0.95), 0);
  EXPECT_EQ(evaluationStaysAtLeast(log, 0.95), 0);
}

namespace {

ompl_dqn::learning::ExperimentPlan planOf(std::vector<std::string> settings, int seeds,
                                          int ablationSeeds = 3) {
  ompl_dqn::learning::ExperimentPlan p;
  p.settings = std::move(settings);
  p.seeds = seeds;
  p.ablationSeeds = ablationSeeds;
  return p;
}

}  // namespace

// Issue 10: the ablation flag was computed from the default --settings, so `--settings paper --seeds 1`
// scheduled 16 runs (4 + 12 ablations) instead of 4.
TEST(ExperimentSchedule, AblationsFollowTheSettingsGiven) {
  using ompl_dqn::learning::scheduleRuns;
  EXPECT_EQ(scheduleRuns(planOf({"paper"}, 1)).size(), 4u);  // 1 setting x 2 kinds x 2 replays
  EXPECT_EQ(scheduleRuns(planOf({"paper", "curriculum"}, 3)).size(), 24u);
  EXPECT_EQ(scheduleRuns(planOf({"defaults"}, 1)).size(), 4u + 4u * 3u);  // + 4 arms x complex x 3 seeds
  EXPECT_EQ(scheduleRuns(planOf({"paper", "curriculum", "defaults"}, 5)).size(), 60u + 12u);
  EXPECT_EQ(scheduleRuns(planOf({"defaults"}, 2, 0)).size(), 8u);  // --ablation-seeds 0
  ompl_dqn::learning::ExperimentPlan simpleOnly = planOf({"defaults"}, 1, 2);
  simpleOnly.kinds = {"simple"};  // the ablations run on complex maps only
  EXPECT_EQ(scheduleRuns(simpleOnly).size(), 2u);
}

TEST(ExperimentSchedule, RunsComeInTheirOrderWithTheirNames) {
  const auto runs = ompl_dqn::learning::scheduleRuns(planOf({"defaults"}, 1, 1));
  ASSERT_EQ(runs.size(), 8u);
  EXPECT_EQ(runs[0].name(), "defaults_complex_uniform_s1");
  EXPECT_EQ(runs[1].name(), "defaults_complex_screened_s1");
  EXPECT_EQ(runs[2].name(), "defaults_simple_uniform_s1");
  EXPECT_EQ(runs[4].name(), "key_code_action_complex_screened_s1");
  EXPECT_EQ(runs[7].name(), "no-progress-term_complex_screened_s1");
}

TEST(ExperimentReport, RunsCsvHasOneRowARunInTheMetricColumns) {
  using namespace ompl_dqn::learning;
  RunMetrics a{{"paper", "complex", "uniform", 2}, {{"episodes", 300}, {"test_plain", 0.123456789}}};
  RunMetrics b{{"cap=2", "complex", "screened", 1}, {{"steps", 1e6}}};
  const std::string csv = runsCsv({a, b});
  EXPECT_EQ(
      csv,
      "run,setting,kind,replay,seed,episodes,steps,wall_time_s,eval_best,loss_converged_episode,"
      "eval_first_at_threshold,eval_stays_at_threshold,protocol_plain,protocol_safeguards,test_plain,"
      "test_plain_length_ratio,test_safeguards,test_safeguards_length_ratio\n"
      "paper_complex_uniform_s2,paper,complex,uniform,2,300,nan,nan,nan,nan,nan,nan,nan,nan,0.12345679,nan,"
      "nan,nan\n"
      "cap_2_complex_screened_s1,cap=2,complex,screened,1,nan,1000000,nan,nan,nan,nan,nan,nan,nan,nan,nan,"
      "nan,nan\n");
  EXPECT_EQ(runMetricNames().size(), 13u);
}

namespace {

// The line of \p md that starts with \p prefix ("" when there is none).
std::string lineStarting(const std::string& md, const std::string& prefix) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(prefix, 0) == 0) return line;
  return "";
}

}  // namespace

TEST(ExperimentReport, ResultsTableCellsFromHandMadeRuns) {
  using namespace ompl_dqn::learning;
  ReportInput in;
  in.command = "ompl_dqn reproduce --settings paper --kinds complex";
  in.plan.settings = {"paper"};
  in.plan.kinds = {"complex"};
  in.plan.seeds = 3;
  in.protocolMaps = 20;
  in.testMaps = 100;
  in.episodes = {{"paper", 300}, {"curriculum", 300}, {"defaults", 300}};
  const auto uniform = [](std::uint64_t seed, double protocol, double converged, double first, double time) {
    return RunMetrics{{"paper", "complex", "uniform", seed},
                      {{"protocol_plain", protocol},
                       {"test_plain", 0.4},
                       {"test_safeguards", 0.9},
                       {"test_safeguards_length_ratio", 1.1},
                       {"loss_converged_episode", converged},
                       {"eval_best", 0.5},
                       {"eval_first_at_threshold", first},
                       {"eval_stays_at_threshold", 0},
                       {"wall_time_s", time}}};
  };
  in.runs = {uniform(1, 0.5, 100, 0, 10), uniform(2, 0.6, 200, 100, 20), uniform(3, 0.7, 300, 200, 30)};
  for (std::uint64_t seed : {1, 2})
    in.runs.push_back(
        {{"paper", "complex", "screened", seed}, {{"protocol_plain", 0.8}, {"wall_time_s", 60}}});
  GreedyBaseline g;
  g.protocolPlain = {20, 5, {}};
  g.testPlain = {100, 30, {}};
  g.testSafe = {4, 3, {1.0, 1.25, 1.5}};
  in.baselines["complex"] = g;
  in.figures[{"paper", "complex"}] = {"figure3_paper_complex.png", {"paths_a.png", "paths_b.png"}};
  in.jobs = 2;
  in.invocationSeconds = 90;
  const std::string md = resultsMarkdown(in);

  // 3 seeds: t(0.975, 2) = 4.303; 2 seeds: t(0.975, 1) = 12.706; rates clipped to [0, 1], episodes and
  // times to [0, inf), length ratios to [1, inf).
  EXPECT_EQ(
      lineStarting(md, "| complex | uniform"),
      "| complex | uniform (3 seeds) | 60.0 [35.2, 84.8] | 40.0 [40.0, 40.0] | 90.0 [90.0, 90.0] | "
      "1.100 [1.100, 1.100] | 200 [0, 448] | 50.0 [50.0, 50.0] | 150 [0, 785] (1 never) / – (3 never) | "
      "20 [0, 45] | 55 |");
  // Missing measurements are "–"; a seed that never reached a threshold counts as never.
  EXPECT_EQ(
      lineStarting(md, "| complex | screened"),
      "| complex | screened (2 seeds) | 80.0 [80.0, 80.0] | – | – | – | – | – | – (2 never) / – (2 never) | "
      "60 [60, 60] | 70 |");
  // Paired by seed: seeds 1 and 2 only, differences 0.3 and 0.2.
  EXPECT_EQ(lineStarting(md, "| complex | **screened - uniform**"),
            "| complex | **screened - uniform** (paired) | 25.0 [-38.5, 88.5] | – | – | | | | | | 15 |");
  EXPECT_EQ(lineStarting(md, "| complex | GridGreedy"),
            "| complex | GridGreedy (no learning) | 25.0 | 30.0 | 75.0 | 1.250 | | | | | |");
  EXPECT_EQ(lineStarting(md, "![Figure 3"),
            "![Figure 3, complex, paper](reproduce/figure3_paper_complex.png)");
  EXPECT_EQ(
      lineStarting(md, "<img"),
      "<img src=\"reproduce/paths_a.png\" width=\"240\"> <img src=\"reproduce/paths_b.png\" width=\"240\"> ");
  EXPECT_EQ(
      lineStarting(md, "Made by"),
      "Made by `ompl_dqn reproduce --settings paper --kinds complex` (`scripts/run_reproduce.sh` runs the "
      "default). Every number below comes from that command; nothing here is typed by hand. Per-run "
      "figures: [`reproduce/runs.csv`](reproduce/runs.csv).");
  EXPECT_EQ(
      lineStarting(md, "Training the"),
      "Training the 5 runs took 3.0 minutes of training time in all (each run on one core, 2 at a time). "
      "This invocation took 1.5 minutes; runs already on disk (`reproduce/runs/`) are reused, not "
      "retrained.");
  EXPECT_EQ(md.find("## Ablations"), std::string::npos);  // the plan has no defaults setting
  EXPECT_EQ(md.find("## Setting: defaults"), std::string::npos);
  EXPECT_EQ(md.find("## Setting: general"), std::string::npos);
  // The settings list is describeConfig's, without a run's seed and output.
  for (const auto& [k, v] : describeConfig(TrainerConfig::paperWorlds())) {
    const std::string item = "`" + k + "`=" + v;
    EXPECT_EQ(md.find(item) != std::string::npos, k != "seed" && k != "output") << item;
  }
}

TEST(ExperimentReport, AblationTableListsTheDefaultsThenEachArm) {
  using namespace ompl_dqn::learning;
  ReportInput in;
  in.plan.settings = {"defaults"};
  in.plan.kinds = {"complex"};
  in.plan.seeds = 1;
  in.plan.ablationSeeds = 1;
  for (const std::string arm : {"cap=2", "defaults", "no-progress-term"})
    in.runs.push_back({{arm, "complex", "screened", 1}, {{"test_plain", 0.25}, {"wall_time_s", 7}}});
  const std::string md = resultsMarkdown(in);
  const std::string table = md.substr(md.find("## Ablations"));
  EXPECT_NE(table.find("| complex | defaults (1 seeds) | 25.0 | – | – | 7 |\n"
                       "| complex | cap=2 (1 seeds) | 25.0 | – | – | 7 |\n"
                       "| complex | no-progress-term (1 seeds) | 25.0 | – | – | 7 |\n\n"),
            std::string::npos)
      << table;
}

TEST(ExperimentSchedule, GeneralTrainsOncePerSeedAndReplayOnTheMixtureThenItsArms) {
  using ompl_dqn::learning::scheduleRuns;
  const auto runs = scheduleRuns(planOf({"general"}, 2, 1));
  ASSERT_EQ(runs.size(), 4u + 9u);  // 2 replays x 2 seeds, not per kind; + 9 arms x 1 seed
  EXPECT_EQ(runs[0].name(), "general_mixture_uniform_s1");
  EXPECT_EQ(runs[1].name(), "general_mixture_uniform_s2");
  EXPECT_EQ(runs[2].name(), "general_mixture_screened_s1");
  EXPECT_EQ(runs[4].name(), "regret-weight_0_mixture_screened_s1");
  EXPECT_EQ(runs[5].name(), "margin-loss_mixture_screened_s1");
  EXPECT_EQ(runs[6].name(), "label-visit-penalty_0_mixture_screened_s1");
  EXPECT_EQ(runs[7].name(), "window-prior_off_mixture_screened_s1");
  EXPECT_EQ(runs[8].name(), "canonical-frame_off_mixture_screened_s1");
  EXPECT_EQ(runs[9].name(), "visit-cap_1_mixture_screened_s1");
  EXPECT_EQ(runs[10].name(), "step-cost_0.01_mixture_screened_s1");
  EXPECT_EQ(runs[11].name(), "coarse-radius_2_mixture_screened_s1");
  EXPECT_EQ(runs[12].name(), "dueling_on_mixture_screened_s1");
  EXPECT_EQ(scheduleRuns(planOf({"general"}, 2, 0)).size(), 4u);  // --ablation-seeds 0
  // Each setting's arms follow it: 4 defaults + 4 defaults' arms + 2 general + 9 general arms.
  EXPECT_EQ(scheduleRuns(planOf({"defaults", "general"}, 1, 1)).size(), 19u);
  EXPECT_EQ(scheduleRuns(planOf({"paper", "curriculum", "defaults"}, 5)).size(), 72u);
}

TEST(AblationArms, EachArmChangesOnlyWhatItNamesOfTheSettingItVaries) {
  // (arm, the describeConfig entries it changes) against its setting's config: one option each, but the
  // margin-loss arm, which swaps the regret loss for the margin loss.
  using Entries = std::vector<std::pair<std::string, std::string>>;
  const std::vector<std::pair<std::string, Entries>> expected{
      {"regret-weight=0", {{"regret_weight", "0"}}},
      {"margin-loss", {{"margin_weight", "10"}, {"regret_weight", "0"}}},
      {"label-visit-penalty=0", {{"label_visit_penalty", "0"}}},
      {"window-prior=off", {{"window_prior", "0"}}},
      {"canonical-frame=off", {{"canonical_frame", "0"}}},
      {"visit-cap=1", {{"visit_cap", "1"}}},
      {"step-cost=0.01", {{"step_cost", "0.01"}}},
      {"coarse-radius=2", {{"coarse_radius", "2"}}},
      {"dueling=on", {{"dueling", "1"}}}};
  ASSERT_EQ(generalAblationArms().size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const AblationArm& arm = generalAblationArms()[i];
    EXPECT_EQ(arm.name, expected[i].first);
    TrainerConfig c;
    arm.vary(c);
    c.output = "arm.model";
    EXPECT_NO_THROW(c.validate()) << arm.name;
    const auto base = describeConfig(TrainerConfig{}), varied = describeConfig(c);
    std::vector<std::pair<std::string, std::string>> changed;
    for (const auto& kv : varied)
      if (std::find(base.begin(), base.end(), kv) == base.end()) changed.push_back(kv);
    std::sort(changed.begin(), changed.end());
    EXPECT_EQ(changed, expected[i].second) << arm.name;
  }
  for (const AblationArm& arm : ablationArms()) {
    TrainerConfig c = TrainerConfig::paperWorlds();
    arm.vary(c);
    const auto base = describeConfig(TrainerConfig::paperWorlds()), varied = describeConfig(c);
    int changed = 0;
    for (const auto& kv : varied) changed += std::find(base.begin(), base.end(), kv) == base.end();
    EXPECT_EQ(changed, 1) << arm.name;
  }
  EXPECT_EQ(findAblationArm("cap=2"), &ablationArms()[1]);
  EXPECT_EQ(findAblationArm("window-prior=off"), &generalAblationArms()[3]);
  EXPECT_EQ(findAblationArm("general"), nullptr);
}

TEST(ExperimentReport, RunsCsvGainsTheGeneralColumnsWhenItHoldsGeneralRuns) {
  RunMetrics paper{{"paper", "complex", "uniform", 1}, {{"test_plain", 0.5}}};
  RunMetrics general{{"window-prior=off", kMixtureKind, "screened", 2}, {{"mazes_safeguards", 0.25}}};
  EXPECT_EQ(generalMetricNames(),
            (std::vector<std::string>{"complex_plain", "complex_safeguards", "simple_plain",
                                      "simple_safeguards", "random_safeguards", "rooms_safeguards",
                                      "mazes_safeguards", "corridors_safeguards", "offices_safeguards"}));
  const std::string csv = runsCsv({paper, general});
  std::istringstream in(csv);
  std::string header, a, b;
  std::getline(in, header);
  std::getline(in, a);
  std::getline(in, b);
  EXPECT_NE(header.find(",test_safeguards_length_ratio,complex_plain,"), std::string::npos) << header;
  EXPECT_EQ(header.substr(header.size() - std::string(",offices_safeguards").size()), ",offices_safeguards");
  EXPECT_EQ(a.substr(a.size() - 9 * 4), std::string(",nan,nan,nan,nan,nan,nan,nan,nan,nan"));
  EXPECT_EQ(b.rfind("window-prior_off_mixture_screened_s2,window-prior=off,mixture,screened,2,", 0), 0u);
  EXPECT_EQ(b.substr(b.size() - 21), ",nan,nan,0.25,nan,nan");
  EXPECT_EQ(runsCsv({paper}).find("complex_plain"),
            std::string::npos);  // the paper comparison's columns only
}

TEST(GeneralTestSets, PaperTestMapsOfBothKindsAndQueriesOfEveryFamilyAt32) {
  const GeneralTestSets sets = generalTestSets(3, 2);
  const auto complex = protocolMaps(75, 3, findMapKind("complex")->testSeed);
  ASSERT_EQ(sets.complex.size(), 3u);
  ASSERT_EQ(sets.simple.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(sets.complex[i].grid.cells(), complex[i].grid.cells());
  ASSERT_EQ(sets.families.size(), maps::allMapFamilies().size());
  for (std::size_t f = 0; f < sets.families.size(); ++f) {
    EXPECT_EQ(sets.families[f].first, maps::mapFamilyName(maps::allMapFamilies()[f]));
    ASSERT_EQ(sets.families[f].second.size(), 2u);
    for (const maps::RandomWorld& w : sets.families[f].second) {
      EXPECT_EQ(w.grid.width(), kGeneralTestSide);
      EXPECT_EQ(w.grid.height(), kGeneralTestSide);
      EXPECT_TRUE(maps::GridSearch().astar(w.grid, w.start, w.goal).solved());
      // drawQuery's distance is the octile one.
      const int dx = std::abs(w.start.x - w.goal.x), dy = std::abs(w.start.y - w.goal.y);
      EXPECT_GE(std::max(dx, dy) + (maps::kSqrt2 - 1.0) * std::min(dx, dy), kGeneralTestSide / 4.0);
    }
  }
  // The same seed gives the same queries; another seed others.
  const auto again = familyTestQueries(maps::MapFamily::Rooms, kGeneralTestSide, 2);
  EXPECT_EQ(again[1].grid.cells(), sets.families[1].second[1].grid.cells());
  EXPECT_EQ(again[1].start, sets.families[1].second[1].start);
  EXPECT_NE(familyTestQueries(maps::MapFamily::Rooms, kGeneralTestSide, 2, 7)[0].grid.cells(),
            again[0].grid.cells());
}

TEST(GeneralTestSets, FiguresOfAPolicyArePlainAndSafeguardedSuccessBySet) {
  // complex: a wall with a gap (plain greedy walks into it, the safeguards go around); simple: an empty
  // world; the families: mixes of the empty world and one whose goal is walled off (every policy fails).
  maps::OccupancyGrid wall(5, 5, 1.0), closed(5, 5, 1.0);
  for (int y = 0; y < 5; ++y) (y > 0 ? wall : closed).set({2, y}, maps::CellState::Occupied);
  for (int y = 1; y < 5; ++y) closed.set({2, y}, maps::CellState::Occupied);
  const maps::RandomWorld walled{wall, {0, 4}, {4, 4}, 1}, shut{closed, {0, 4}, {4, 4}, 1};
  const maps::RandomWorld open{maps::OccupancyGrid(5, 5, 1.0), {0, 4}, {4, 0}, 0};
  const GeneralTestSets sets{{walled},
                             {open},
                             {{"random", {shut}},
                              {"rooms", {open}},
                              {"mazes", {shut, open}},
                              {"corridors", {open, open, open, shut}},
                              {"offices", {shut, shut, shut, walled}}}};
  const TestedPolicy greedy = controlPolicies()[0];
  ASSERT_EQ(greedy.name, "GridGreedy");
  const std::map<std::string, double> figures = generalTestFigures(greedy, sets);
  const std::map<std::string, double> expected{
      {"complex_plain", 0.0},     {"complex_safeguards", 1.0},    {"simple_plain", 1.0},
      {"simple_safeguards", 1.0}, {"random_safeguards", 0.0},     {"rooms_safeguards", 1.0},
      {"mazes_safeguards", 0.5},  {"corridors_safeguards", 0.75}, {"offices_safeguards", 0.25}};
  EXPECT_EQ(figures, expected);
}

TEST(ExperimentReport, GeneralSectionHasEveryArmTheDifferenceAndTheControls) {
  ReportInput in;
  in.plan.settings = {"general"};
  in.plan.seeds = 2;
  in.plan.ablationSeeds = 1;
  in.episodes = {{"general", 6000}};
  const auto run = [](const std::string& arm, const std::string& replay, std::uint64_t seed, double complex,
                      double time) {
    return RunMetrics{{arm, kMixtureKind, replay, seed}, {{"complex_plain", complex}, {"wall_time_s", time}}};
  };
  in.runs = {run("general", "uniform", 1, 0.5, 10), run("general", "uniform", 2, 0.7, 20),
             run("general", "screened", 1, 0.8, 10), run("general", "screened", 2, 0.8, 20),
             run("window-prior=off", "screened", 1, 0.25, 7)};
  in.generalControls = {{"GridGreedy", {{"complex_plain", 0.0}, {"offices_safeguards", 0.5}}}};
  in.figures[{"general", kMixtureKind}] = {"figure3_general_mixture.png", {}};
  const std::string md = resultsMarkdown(in);
  const std::string none = " – | – | – | – | – | – | – | –";  // the 8 figures these runs lack
  // 2 seeds: t(0.975, 1) = 12.706; rates clipped to [0, 1], differences to [-1, 1], times to [0, inf).
  EXPECT_EQ(lineStarting(md, "| general | uniform"),
            "| general | uniform (2 seeds) | 60.0 [0.0, 100.0] |" + none + " | – | 15 [0, 79] |");
  EXPECT_EQ(lineStarting(md, "| general | screened"),
            "| general | screened (2 seeds) | 80.0 [80.0, 80.0] |" + none + " | – | 15 [0, 79] |");
  EXPECT_EQ(lineStarting(md, "| general | **screened - uniform**"),
            "| general | **screened - uniform** (paired) | 20.0 [-100.0, 100.0] |" + none + " | – | |");
  EXPECT_EQ(lineStarting(md, "| window-prior=off"),
            "| window-prior=off | screened (1 seeds) | 25.0 |" + none + " | – | 7 |");
  EXPECT_EQ(lineStarting(md, "| margin-weight=0"), "");  // no runs: no row
  EXPECT_EQ(lineStarting(md, "| GridGreedy"),
            "| GridGreedy | (no learning) | 0.0 | – | – | – | – | – | – | – | 50.0 | | |");
  EXPECT_EQ(lineStarting(md, "![Figure 3 form, general]"),
            "![Figure 3 form, general](reproduce/figure3_general_mixture.png)");
  // The arms are described by what they change; the kind tables of the other settings are absent.
  EXPECT_NE(md.find("*canonical-frame=off*: `canonical_frame`=0"), std::string::npos);
  EXPECT_EQ(md.find("## Ablations"), std::string::npos);
  EXPECT_EQ(md.find("| Kind |"), std::string::npos);
  EXPECT_EQ(md.find("**Settings.**"), std::string::npos);  // the paper-world settings are not described
}
