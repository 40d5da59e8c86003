#include "ompl_dqn/plugin/DQNPlanner.h"

#include <ompl/util/Exception.h>

#include "CheckedParam.h"

namespace ompl_dqn::plugin {

DQNPlanner::DQNPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name)
    : RolloutPlanner(si, name) {
  declareCheckedParam<std::string>(params_, "model", this, &DQNPlanner::setModel, &DQNPlanner::getModel);
}

void DQNPlanner::setModel(const std::string& file) {
  if (file == modelFile_ && policy_) return;  // loaded once
  try {
    policy_ = std::make_unique<learning::Policy>(learning::Policy::load(file));
  } catch (const std::exception& e) {
    throw ompl::Exception(getName(), std::string("cannot load the model: ") + e.what());
  }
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
