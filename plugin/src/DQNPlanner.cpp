#include "ompl_dqn/plugin/DQNPlanner.h"

#include <ompl/util/Exception.h>

#include "CheckedParam.h"

namespace ompl_dqn::plugin {

DQNPlanner::DQNPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name)
    : RolloutPlanner(si, name) {
  declareCheckedParam<std::string>(params_, "model", this, &DQNPlanner::setModel, &DQNPlanner::getModel);
  declareCheckedParam<std::string>(params_, "precision", this, &DQNPlanner::setPrecision,
                                   &DQNPlanner::getPrecision, "float32,int8");
  declareCheckedParam<double>(params_, "correction_scale", this, &DQNPlanner::setCorrectionScale,
                              &DQNPlanner::getCorrectionScale, "0.:0.05:4.");
}

void DQNPlanner::setCorrectionScale(double scale) {
  if (!(scale >= 0.0 && scale <= learning::kMaxCorrectionScale))
    throw ompl::Exception(getName(), "correction_scale must be in [0, 4], got " + std::to_string(scale));
  if (policy_) applyCorrectionScale(*policy_, scale);
  correctionScale_ = scale;
}

void DQNPlanner::applyCorrectionScale(learning::Policy& policy, double scale) const {
  try {
    policy.setCorrectionScale(scale);
  } catch (const std::invalid_argument& e) {
    throw ompl::Exception(getName(), std::string("correction_scale: ") + e.what());
  }
}

void DQNPlanner::setPrecision(const std::string& precision) {
  try {
    precision_ = learning::parsePrecision(precision);
  } catch (const std::invalid_argument& e) {
    throw ompl::Exception(getName(), e.what());
  }
  if (policy_) policy_->setPrecision(precision_);
}

void DQNPlanner::setModel(const std::string& file) {
  if (file == modelFile_ && policy_) return;  // loaded once
  std::unique_ptr<learning::Policy> loaded;
  try {
    loaded = std::make_unique<learning::Policy>(learning::Policy::load(file, precision_));
  } catch (const std::exception& e) {
    throw ompl::Exception(getName(), std::string("cannot load the model: ") + e.what());
  }
  applyCorrectionScale(*loaded, correctionScale_);  // the scale set stays (refused: the old model stays)
  policy_ = std::move(loaded);
  modelFile_ = file;
}

void DQNPlanner::setup() {
  RolloutPlanner::setup();
  if (!policy_)
    throw ompl::Exception(getName(), "no model: set the 'model' parameter to a file from ompl_dqn train");
}

int DQNPlanner::revealRadius() const { return policy_ ? policy_->revealRadius() : 1; }

learning::ActionScorer DQNPlanner::scorer() { return policy_->scorer(); }

learning::FrameFn DQNPlanner::tieFrame() const { return policy_ ? policy_->tieFrame() : learning::FrameFn{}; }

}  // namespace ompl_dqn::plugin
