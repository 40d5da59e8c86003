#pragma once
// Figures of the command-line tool, drawn with cairo.

#include <cmath>
#include <string>
#include <vector>

#include "ompl_dqn/maps/Render.h"
#include "ompl_dqn/plugin/GridBenchmark.h"

namespace ompl_dqn::cli {

/// A distinct colour for series i.
maps::Colour seriesColour(std::size_t i);

/// Two panels: success rate per planner (bars) and solve time per planner (box plots, log scale, ms).
/// Written atomically.
void writeBenchmarkFigure(const std::string& file, const std::string& title,
                          const std::vector<plugin::RunRecord>& runs,
                          const std::vector<std::string>& planners);

/// One line of a line chart.
struct Series {
  std::string name;               ///< Legend text.
  std::vector<double> x;          ///< Abscissae.
  std::vector<double> y;          ///< Ordinates (NaN: gap).
  maps::Colour colour;            ///< Colour.
  bool points{false};             ///< Draw markers instead of a line.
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

/// Panels side by side under a title. Written atomically.
void writeLineChart(const std::string& file, const std::string& title, const std::vector<Panel>& panels);

/// Moving average of \p v over a window of \p w (NaNs skipped).
std::vector<double> movingAverage(const std::vector<double>& v, std::size_t w);

}  // namespace ompl_dqn::cli
