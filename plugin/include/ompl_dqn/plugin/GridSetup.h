#pragma once
/// \file GridSetup.h
/// \brief A SimpleSetup over a grid: 2D RealVectorStateSpace, grid validity, exact grid motions.

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <optional>

#include "ompl_dqn/maps/OccupancyGrid.h"
#include "ompl_dqn/plugin/GridStateValidityChecker.h"

namespace ompl_dqn::plugin {

/// \brief A SimpleSetup whose space is the grid's world rectangle (a 2D RealVectorStateSpace, metres),
/// whose validity checker is a GridStateValidityChecker and whose motion validator is a GridMotionValidator.
///
/// When \p start and \p goal are given, they are set as the centres of those cells (goal threshold 1e-9).
/// Throws ompl::Exception when the grid is empty.
ompl::geometric::SimpleSetupPtr makeGridSetup(std::shared_ptr<const maps::OccupancyGrid> grid,
                                              std::optional<maps::Cell> start = std::nullopt,
                                              std::optional<maps::Cell> goal = std::nullopt);

/// \brief Sets the start and goal of \p ss to the centres of cells \p start and \p goal.
void setGridStartAndGoal(ompl::geometric::SimpleSetup& ss, maps::Cell start, maps::Cell goal);

/// \brief The (x, y) of a 2D RealVectorStateSpace state.
maps::WorldPoint toWorld(const ompl::base::State* state);

/// \brief The grid checker of \p ss (makeGridSetup installs one); throws ompl::Exception otherwise.
const GridStateValidityChecker& gridCheckerOf(const ompl::geometric::SimpleSetup& ss);

}  // namespace ompl_dqn::plugin
