#pragma once
/// \file GridMotionValidator.h
/// \brief Exact motion checking on an OccupancyGrid: no sampling resolution to tune.

#include <ompl/base/MotionValidator.h>

#include <memory>

#include "ompl_dqn/plugin/GridStateValidityChecker.h"

namespace ompl_dqn::plugin {

/// \brief A straight motion is valid iff every grid cell the segment touches is free
/// (maps::segmentFree): cells are closed squares, so motions cannot slip through two obstacle cells that
/// touch at a corner, and a move between cell centres is valid exactly when the grid's no-corner-cutting
/// rule allows it. Sampling-based planners and the grid planners then share one free space.
class GridMotionValidator : public ompl::base::MotionValidator {
 public:
  /// \brief Validates motions of \p si on the grid of \p checker (followed when its grid is replaced).
  GridMotionValidator(const ompl::base::SpaceInformationPtr& si,
                      std::shared_ptr<const GridStateValidityChecker> checker);

  /// \brief True when the segment s1-s2 touches only free cells.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// \brief As above; on failure sets \p lastValid to the last free state on the segment and its fraction.
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;
  /// \brief The validity checker whose grid the motions are checked on.
  const GridStateValidityChecker& checker() const { return *checker_; }

 private:
  std::shared_ptr<const GridStateValidityChecker> checker_;
};

}  // namespace ompl_dqn::plugin
