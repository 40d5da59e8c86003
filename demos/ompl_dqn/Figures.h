#pragma once
// Figures of the command-line tool, drawn with cairo.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/plugin/GridBenchmark.h"

namespace ompl_dqn::cli {

/// A distinct colour for series i.
maps::Colour seriesColour(std::size_t i);

/// Axis ticks in [lo, hi]: the multiples of the smallest step of the form 1, 2 or 5 x 10^k that gives at most
/// five of them (0, 2000, 4000, 6000 for [0, 6000]); {lo} when the range is empty.
std::vector<double> niceTicks(double lo, double hi);

/// Where writeBenchmarkFigure draws: three panels side by side under a title, a line of notes below them, the
/// page sized from cairo's extents of every text (maps::measureText), so that no label is clipped.
struct BenchmarkFigureLayout {
  maps::PixelRect page;                   ///< The whole picture; x = y = 0.
  std::array<maps::PixelRect, 3> panels;  ///< Plot areas: success (%), length / grid optimum, time (ms, log).
  double lengthLow{1.0};                  ///< Bottom of the length panel (a length ratio).
  double lengthHigh{2.0};                 ///< Top of the length panel.
  int timeLowDecade{-3};                  ///< Bottom of the time panel: 10^timeLowDecade ms.
  int timeHighDecade{0};                  ///< Top of the time panel.
  std::array<std::vector<double>, 3> ticks;  ///< The y values of each panel's ticks (time: ms).
  std::vector<maps::FigureText> texts;       ///< Every text: title, tick labels, axis titles, planner names,
                                             ///< values on the bars, notes.
  /// \brief The page y of \p value on panel \p panel's axis.
  double y(std::size_t panel, double value) const;
  /// \brief The page x of the centre of planner \p i's slot on panel \p panel.
  double x(std::size_t panel, std::size_t i) const;
  std::size_t planners{0};  ///< Slots a panel.
};

/// The layout of writeBenchmarkFigure for \p runs of \p planners.
BenchmarkFigureLayout layoutBenchmarkFigure(const std::string& title,
                                            const std::vector<plugin::RunRecord>& runs,
                                            const std::vector<std::string>& planners);

/// Three panels: success rate per planner (bars), path length over the grid optimum of its successful runs
/// (box plots) and solve time per planner (box plots, log scale, ms). Written atomically.
void writeBenchmarkFigure(const std::string& file, const std::string& title,
                          const std::vector<plugin::RunRecord>& runs,
                          const std::vector<std::string>& planners);

/// One line of a line chart.
struct Series {
  std::string name;                   ///< Legend text.
  std::vector<double> x;              ///< Abscissae.
  std::vector<double> y;              ///< Ordinates (NaN: gap).
  maps::Colour colour;                ///< Colour.
  bool points{false};                 ///< Draw markers instead of a line.
  std::vector<double> low{}, high{};  ///< A band around the line, shaded (empty: none).
};

/// One panel of a line chart.
struct Panel {
  std::string xlabel;           ///< x axis label.
  std::string ylabel;           ///< y axis label.
  std::vector<Series> series;   ///< Lines.
  bool logY{false};             ///< Logarithmic y axis.
  double ymin{NAN}, ymax{NAN};  ///< Fixed y range (NaN: from the data).
};

/// Where writeLineChart draws: panels side by side under a title, each with its legend below it (outside the
/// plot), the page sized from cairo's extents of every text so that no label is clipped.
struct LineChartLayout {
  maps::PixelRect page;                       ///< The whole picture; x = y = 0.
  std::vector<maps::PixelRect> plots;         ///< The plot area of each panel.
  std::vector<std::array<double, 4>> ranges;  ///< Each panel's x and y range: xlo, xhi, ylo, yhi.
  /// \brief Legend samples: for each panel, one rectangle per named series (in series order).
  std::vector<std::vector<maps::PixelRect>> samples;
  std::vector<maps::FigureText> texts;  ///< Every text.
};

/// The layout of writeLineChart.
LineChartLayout layoutLineChart(const std::string& title, const std::vector<Panel>& panels);

/// Panels side by side under a title. Written atomically.
void writeLineChart(const std::string& file, const std::string& title, const std::vector<Panel>& panels);

/// Moving average of \p v over a window of \p w (NaNs skipped).
std::vector<double> movingAverage(const std::vector<double>& v, std::size_t w);

}  // namespace ompl_dqn::cli
