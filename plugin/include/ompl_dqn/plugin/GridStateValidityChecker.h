#pragma once
/// \file GridStateValidityChecker.h
/// \brief OMPL state validity on an OccupancyGrid.

#include <ompl/base/StateValidityChecker.h>

#include <memory>

#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::plugin {

/// \brief A state (x, y) of a 2D RealVectorStateSpace is valid iff the grid cell containing it is free.
///
/// Planners of this project look for this checker: when the validity checker is one, they plan on its grid.
class GridStateValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// \brief Checks states of \p si against \p grid.
  GridStateValidityChecker(const ompl::base::SpaceInformationPtr& si,
                           std::shared_ptr<const maps::OccupancyGrid> grid);

  /// \brief True when the state's cell is in bounds and free.
  bool isValid(const ompl::base::State* state) const override;

  /// \brief The grid checked against.
  const maps::OccupancyGrid& grid() const { return *grid_; }
  /// \brief Shared ownership of the grid.
  const std::shared_ptr<const maps::OccupancyGrid>& gridPtr() const { return grid_; }
  /// \brief Replaces the grid (same size expected by the state space bounds); for benchmarks over map sets.
  void setGrid(std::shared_ptr<const maps::OccupancyGrid> grid);

 private:
  std::shared_ptr<const maps::OccupancyGrid> grid_;
};

/// \brief The grid checker of \p si, or nullptr when its validity checker is not a GridStateValidityChecker.
const GridStateValidityChecker* gridChecker(const ompl::base::SpaceInformation& si);

}  // namespace ompl_dqn::plugin
