// The tool's charts: every label inside the page (measured with cairo, not guessed), panels apart, the
// length panel's range from the successful runs, legends outside the plots.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../maps/TempDir.h"
#include "Figures.h"
#include "ompl_dqn/maps/Image.h"

using namespace ompl_dqn;
using cli::BenchmarkFigureLayout;

namespace {

plugin::RunRecord run(const std::string& planner, bool success, double length, double optimal, double ms) {
  plugin::RunRecord r;
  r.planner = planner;
  r.success = r.solved = r.strictlyCorrect = success;
  r.length = length;
  r.optimal = optimal;
  r.time = ms / 1e3;
  r.solveTime = ms / 2e3;
  return r;
}

const std::string kLong = "gridwindow_with_a_rather_long_name_that_used_to_run_off_the_right_edge";

std::vector<plugin::RunRecord> someRuns() {
  return {run("GridAStar", true, 10.0, 10.0, 0.5), run("GridAStar", true, 12.0, 12.0, 0.7),
          run("DQN", true, 12.5, 10.0, 2.0),       run("DQN", true, 18.0, 12.0, 3.0),
          run(kLong, false, 0.0, 10.0, 40.0),      run(kLong, false, 30.0, 12.0, 50.0)};
}

void expectOnThePage(const maps::PixelRect& page, const std::vector<maps::FigureText>& texts) {
  EXPECT_EQ(page.x, 0.0);
  EXPECT_EQ(page.y, 0.0);
  for (const maps::FigureText& t : texts) {
    EXPECT_TRUE(page.contains(t.box))
        << "'" << t.text << "' at [" << t.box.x << ", " << t.box.right() << "] x [" << t.box.y << ", "
        << t.box.bottom() << "] leaves the " << page.width << " x " << page.height << " page";
    EXPECT_GT(t.box.width, 0.0) << t.text;
    EXPECT_GT(t.box.height, 0.0) << t.text;
  }
}

}  // namespace

TEST(BenchmarkFigure, ALongPlannerNameAsTheLastLabelFitsInsideThePage) {
  const std::vector<std::string> planners{"GridAStar", "DQN", kLong};
  const BenchmarkFigureLayout L = cli::layoutBenchmarkFigure("a title", someRuns(), planners);
  expectOnThePage(L.page, L.texts);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_TRUE(L.page.contains(L.panels[p]));
    for (std::size_t q = p + 1; q < 3; ++q) EXPECT_FALSE(L.panels[p].intersects(L.panels[q]));
  }
  // The long name is measured with cairo at the layout's size and angle: its box is the one drawn, and the
  // page reaches past its right end (the last label of the last panel).
  const maps::FigureText alone = maps::measureText(kLong, 11, false, -M_PI / 5);
  std::size_t found = 0;
  for (const maps::FigureText& t : L.texts) {
    if (t.text != kLong) continue;
    ++found;
    EXPECT_DOUBLE_EQ(t.box.width, alone.box.width);
    EXPECT_DOUBLE_EQ(t.box.height, alone.box.height);
    EXPECT_GT(t.box.width, 300.0);  // it is long: 355 px wide at 36 degrees
  }
  EXPECT_EQ(found, 3u);  // under each panel
  // Planner names lie below the plots, axis titles beside them: no rotated text covers a plot but the mark
  // of a planner without successes, inside the length panel.
  for (const maps::FigureText& t : L.texts) {
    if (t.angle == 0.0 || t.text == "no success") continue;
    for (const maps::PixelRect& panel : L.panels)
      EXPECT_FALSE(panel.intersects(t.box)) << "'" << t.text << "' covers a panel";
  }
  // Horizontal texts stay off the plots, but for the success rates above (or on) the bars.
  for (const maps::FigureText& t : L.texts) {
    if (t.angle != 0.0) continue;
    for (std::size_t p = 0; p < 3; ++p)
      EXPECT_TRUE(!L.panels[p].intersects(t.box) || (p == 0 && (t.text == "100" || t.text == "0")))
          << "'" << t.text << "' covers panel " << p;
  }
}

TEST(BenchmarkFigure, TheLengthPanelSpansTheSuccessfulRunsRatiosAndTheOptimum) {
  const std::vector<std::string> planners{"GridAStar", "DQN", kLong};
  const BenchmarkFigureLayout L = cli::layoutBenchmarkFigure("t", someRuns(), planners);
  // Ratios of the successes: 1, 1, 1.25, 1.5 (kLong's 30 / 12 failed and is left out). Step 0.1 (5 steps of
  // 0.5), ends on hundredths: 0.99 (just below the optimum, so that its line shows) and 1.5.
  EXPECT_NEAR(L.lengthLow, 0.99, 1e-12);
  EXPECT_NEAR(L.lengthHigh, 1.5, 1e-12);
  ASSERT_EQ(L.ticks[1].size(), 6u);
  EXPECT_NEAR(L.ticks[1].front(), 1.0, 1e-12);
  EXPECT_NEAR(L.ticks[1].back(), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(L.y(1, L.lengthHigh), L.panels[1].y);
  EXPECT_DOUBLE_EQ(L.y(1, L.lengthLow), L.panels[1].bottom());
  // Times: 0.25 ms .. 50 ms: decades 10^-1 .. 10^2.
  EXPECT_EQ(L.timeLowDecade, -1);
  EXPECT_EQ(L.timeHighDecade, 2);
  const auto has = [&](const std::string& s) {
    for (const maps::FigureText& t : L.texts)
      if (t.text == s) return true;
    return false;
  };
  EXPECT_TRUE(has("length / grid optimum (successes)"));
  EXPECT_TRUE(has("no success"));  // kLong's slot on the length panel
  EXPECT_TRUE(has("1.5"));
  EXPECT_TRUE(has("100"));  // the success rates above the bars
  EXPECT_TRUE(has("0"));
}

TEST(BenchmarkFigure, IsWrittenAtTheLayoutsSize) {
  TempDir dir;
  const std::vector<std::string> planners{"GridAStar", "DQN", kLong};
  cli::writeBenchmarkFigure(dir.file("s.png"), "t", someRuns(), planners);
  const maps::Image img = maps::readImage(dir.file("s.png"));
  const BenchmarkFigureLayout L = cli::layoutBenchmarkFigure("t", someRuns(), planners);
  EXPECT_EQ(img.width, static_cast<int>(L.page.width));
  EXPECT_EQ(img.height, static_cast<int>(L.page.height));
}

TEST(LineChart, LegendsSitBelowTheirPlotsAndEveryTextOnThePage) {
  cli::Panel loss{"episode", "mean TD loss (log)", {}, true};
  loss.series.push_back({"per episode", {1, 2, 3}, {0.5, 0.2, 0.1}, {0.7, 0.7, 0.9}});
  loss.series.push_back(
      {"a moving average over a window named at length", {1, 2, 3}, {0.5, 0.3, 0.2}, {0, 0, 1}});
  cli::Panel success{"episode", "success (%)", {}, false, 0.0, 100.0};
  success.series.push_back({"greedy, evaluation maps", {1, 2, 3}, {0, 50, 100}, {0, 1, 0}, true});
  const cli::LineChartLayout L = cli::layoutLineChart("training", {loss, success});
  expectOnThePage(L.page, L.texts);
  ASSERT_EQ(L.plots.size(), 2u);
  EXPECT_FALSE(L.plots[0].intersects(L.plots[1]));
  ASSERT_EQ(L.samples.size(), 2u);
  EXPECT_EQ(L.samples[0].size(), 2u);
  EXPECT_EQ(L.samples[1].size(), 1u);
  for (std::size_t p = 0; p < 2; ++p) {
    for (const maps::PixelRect& s : L.samples[p]) EXPECT_GE(s.y, L.plots[p].bottom());
    for (const maps::FigureText& t : L.texts) EXPECT_FALSE(L.plots[p].intersects(t.box)) << t.text;
  }
  EXPECT_DOUBLE_EQ(L.ranges[0][2], 0.1);  // log axis: whole decades
  EXPECT_DOUBLE_EQ(L.ranges[0][3], 1.0);
  EXPECT_EQ(L.ranges[1][3], 100.0);
}

TEST(LineChart, XTicksAreRoundNumbers) {
  EXPECT_EQ(ompl_dqn::cli::niceTicks(0, 6000), (std::vector<double>{0, 2000, 4000, 6000}));
  EXPECT_EQ(ompl_dqn::cli::niceTicks(1, 203), (std::vector<double>{100, 200}));  // episodes 1..203: not 51.5, 102, ...
  const std::vector<double> t = ompl_dqn::cli::niceTicks(0, 1);  // step 0.5 (0.25 is not of the form 1, 2, 5 x 10^k)
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t[1], 0.5);
  EXPECT_EQ(ompl_dqn::cli::niceTicks(3, 3), (std::vector<double>{3}));
}

