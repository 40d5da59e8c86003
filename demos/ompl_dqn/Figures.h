#pragma once
// Figures of the command-line tool, drawn with cairo.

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
                          const std::vector<plugin::RunRecord>& runs, const std::vector<std::string>& planners);

}  // namespace ompl_dqn::cli
