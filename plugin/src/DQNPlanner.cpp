#include "ompl_dqn/plugin/DQNPlanner.h"

#include <ompl/util/Exception.h>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "CheckedParam.h"

namespace ompl_dqn::plugin {

DQNPlanner::DQNPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name)
    : RolloutPlanner(si, name) {
  declareCheckedParam<std::string>(params_, "model", this, &DQNPlanner::setModel, &DQNPlanner::getModel);
}

void DQNPlanner::setModel(const std::string& file) {
  if (file == modelFile_ && agent_) return;  // loaded once
  try {
    learning::Model m = learning::loadModel(file);
    encoder_ = std::make_unique<learning::ObservationEncoder>(m.encoder);
    agent_ = std::make_unique<learning::DqnAgent>(std::move(m.network), learning::AgentConfig{});
  } catch (const std::exception& e) {
    throw ompl::Exception(getName(), std::string("cannot load the model: ") + e.what());
  }
  observation_.resize(static_cast<std::size_t>(encoder_->size()));
  modelFile_ = file;
}

void DQNPlanner::setup() {
  RolloutPlanner::setup();
  if (!agent_)
    throw ompl::Exception(getName(), "no model: set the 'model' parameter to a file from ompl_dqn train");
}

int DQNPlanner::revealRadius() const {
  if (!encoder_) return 1;
  const learning::EncoderConfig& c = encoder_->config();
  return std::max(c.radius, c.coarseRadius * c.coarseBlock + c.coarseBlock / 2);
}

learning::ActionScorer DQNPlanner::scorer() {
  return [this](const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                const std::vector<std::uint16_t>& visits, float scores[learning::kActions]) {
    const int frame = encoder_->encode(grid, agent, goal, visits, observation_.data());
    float canonical[learning::kActions];
    agent_->qValues(observation_.data(), canonical);
    learning::scoresToWorld(frame, canonical, scores);
  };
}

learning::FrameFn DQNPlanner::tieFrame() const {
  if (!encoder_ || !encoder_->config().canonicalFrame) return {};
  const learning::ObservationEncoder* encoder = encoder_.get();
  return [encoder](const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                   const std::vector<std::uint16_t>& visits) {
    return encoder->frame(grid, agent, goal, visits);
  };
}

}  // namespace ompl_dqn::plugin
