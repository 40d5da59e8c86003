#include "ompl_dqn/learning/Policy.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/ModelFile.h"

namespace ompl_dqn::learning {

struct Policy::Impl {
  Mlp network;
  ObservationEncoder encoder;
  // Scratch of one evaluation: the observation, each layer's output and the Q-values (sized once).
  mutable std::vector<float> observation;
  mutable std::vector<Matrix> layerOutputs;
  mutable Matrix q;

  Impl(const Mlp& net, const EncoderConfig& config) : network(net), encoder(config) {
    if (network.inputSize() != encoder.size())
      throw std::invalid_argument("the network reads " + std::to_string(network.inputSize()) +
                                  " inputs, the encoder writes " + std::to_string(encoder.size()));
    if (network.outputSize() != kActions)
      throw std::invalid_argument("the network has " + std::to_string(network.outputSize()) +
                                  " outputs, not one per move (" + std::to_string(kActions) + ")");
    observation.resize(static_cast<std::size_t>(encoder.size()));
  }
};

Policy Policy::load(const std::string& file) { return Policy(loadModel(file)); }

Policy::Policy(const Model& model) : Policy(model.network, model.encoder) {}

Policy::Policy(const Mlp& network, const EncoderConfig& encoder)
    : impl_(std::make_unique<Impl>(network, encoder)) {}

Policy::Policy(const Policy& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}

Policy& Policy::operator=(const Policy& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

Policy::Policy(Policy&&) noexcept = default;
Policy& Policy::operator=(Policy&&) noexcept = default;
Policy::~Policy() = default;

const EncoderConfig& Policy::encoderConfig() const { return impl_->encoder.config(); }

const ObservationEncoder& Policy::encoder() const { return impl_->encoder; }

int Policy::revealRadius() const {
  const EncoderConfig& c = encoderConfig();
  return std::max(c.radius, c.coarseRadius * c.coarseBlock + c.coarseBlock / 2);
}

void Policy::qValues(const float* observation, float q[kActions]) const {
  impl_->network.predictSample(observation, q, impl_->layerOutputs, impl_->q);
}

void Policy::scores(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                    const std::vector<std::uint16_t>& visits, float world[kActions]) const {
  const int frame = impl_->encoder.encode(grid, agent, goal, visits, impl_->observation.data());
  float canonical[kActions];
  qValues(impl_->observation.data(), canonical);
  scoresToWorld(frame, canonical, world);
}

int Policy::greedyMove(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                       const std::vector<std::uint16_t>& visits) const {
  const int frame = impl_->encoder.encode(grid, agent, goal, visits, impl_->observation.data());
  float q[kActions];
  qValues(impl_->observation.data(), q);
  return worldAction(frame, static_cast<int>(std::max_element(q, q + kActions) - q));
}

ActionScorer Policy::scorer() const {
  return [this](const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                const std::vector<std::uint16_t>& visits, float world[kActions]) {
    scores(grid, agent, goal, visits, world);
  };
}

FrameFn Policy::tieFrame() const {
  if (!encoderConfig().canonicalFrame) return {};
  const ObservationEncoder* encoder = &impl_->encoder;
  return [encoder](const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                   const std::vector<std::uint16_t>& visits) { return encoder->frame(grid, agent, goal, visits); };
}

}  // namespace ompl_dqn::learning
