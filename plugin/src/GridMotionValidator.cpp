#include "ompl_dqn/plugin/GridMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include "ompl_dqn/maps/GridSegment.h"
#include "ompl_dqn/plugin/GridSetup.h"

namespace ompl_dqn::plugin {

GridMotionValidator::GridMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                         std::shared_ptr<const GridStateValidityChecker> checker)
    : ompl::base::MotionValidator(si), checker_(std::move(checker)) {}

bool GridMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const bool ok = maps::segmentFree(checker_->grid(), toWorld(s1), toWorld(s2));
  ok ? ++valid_ : ++invalid_;
  return ok;
}

bool GridMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                      std::pair<ompl::base::State*, double>& lastValid) const {
  const double t = maps::freeFraction(checker_->grid(), toWorld(s1), toWorld(s2));
  if (t >= 1.0) {
    ++valid_;
    return true;
  }
  ++invalid_;
  lastValid.second = t < 0.0 ? 0.0 : t;
  if (lastValid.first != nullptr)
    si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
  return false;
}

}  // namespace ompl_dqn::plugin
