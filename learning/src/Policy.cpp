#include "ompl_dqn/learning/Policy.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/ModelFile.h"
#include "ompl_dqn/learning/QuantizedNetwork.h"

namespace ompl_dqn::learning {

const char* precisionName(Precision precision) { return precision == Precision::Int8 ? "int8" : "float32"; }

Precision parsePrecision(const std::string& name) {
  if (name == "int8") return Precision::Int8;
  if (name == "float32") return Precision::Float32;
  throw std::invalid_argument("precision must be int8 or float32, got '" + name + "'");
}

struct Policy::Impl {
  Mlp network;
  ObservationEncoder encoder;
  Precision precision;
  QuantizedNetwork quantized;   // empty unless precision is Int8
  Mlp::DenseLayer trainedLast;  // the network's last layer as loaded, before a correction scale
  double correctionScale{1.0};
  // Scratch of one evaluation: the observation, each layer's output and the Q-values (sized once).
  mutable std::vector<float> observation;
  mutable std::vector<Matrix> layerOutputs;
  mutable Matrix q;

  Impl(const Mlp& net, const EncoderConfig& config, Precision p) : network(net), encoder(config) {
    if (network.inputSize() != encoder.size())
      throw std::invalid_argument("the network reads " + std::to_string(network.inputSize()) +
                                  " inputs, the encoder writes " + std::to_string(encoder.size()));
    if (network.outputSize() != kActions)
      throw std::invalid_argument("the network has " + std::to_string(network.outputSize()) +
                                  " outputs, not one per move (" + std::to_string(kActions) + ")");
    observation.resize(static_cast<std::size_t>(encoder.size()));
    trainedLast = network.layers().back();
    setPrecision(p);
  }

  void setPrecision(Precision p) {
    precision = p;
    quantized = p == Precision::Int8 ? QuantizedNetwork(network) : QuantizedNetwork();
  }
};

Policy Policy::load(const std::string& file, Precision precision) {
  return Policy(loadModel(file), precision);
}

Policy::Policy(const Model& model, Precision precision) : Policy(model.network, model.encoder, precision) {}

Policy::Policy(const Mlp& network, const EncoderConfig& encoder, Precision precision)
    : impl_(std::make_unique<Impl>(network, encoder, precision)) {}

Policy::Policy(const Policy& other) : impl_(std::make_unique<Impl>(*other.impl_)) {}

Policy& Policy::operator=(const Policy& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

Policy::Policy(Policy&&) noexcept = default;
Policy& Policy::operator=(Policy&&) noexcept = default;
Policy::~Policy() = default;

Precision Policy::precision() const { return impl_->precision; }

void Policy::setPrecision(Precision precision) { impl_->setPrecision(precision); }

void Policy::setCorrectionScale(double scale) {
  if (!(scale >= 0.0 && scale <= kMaxCorrectionScale))
    throw std::invalid_argument("correction scale must be in [0, 4], got " + std::to_string(scale));
  if (scale != 1.0 && !impl_->encoder.config().windowPrior)
    throw std::invalid_argument("the model has no window prior: its correction scale must stay 1");
  const auto s = static_cast<float>(scale);
  Mlp::DenseLayer& last = impl_->network.layers().back();
  last.w = impl_->trainedLast.w * s;
  last.b = impl_->trainedLast.b * s;
  impl_->correctionScale = scale;
  impl_->setPrecision(impl_->precision);  // the int8 weights from the scaled layer
}

double Policy::correctionScale() const { return impl_->correctionScale; }

const EncoderConfig& Policy::encoderConfig() const { return impl_->encoder.config(); }

const ObservationEncoder& Policy::encoder() const { return impl_->encoder; }

int Policy::revealRadius() const {
  const EncoderConfig& c = encoderConfig();
  return std::max(c.radius, c.coarseRadius * c.coarseBlock + c.coarseBlock / 2);
}

void Policy::qValues(const float* observation, float q[kActions]) const {
  if (impl_->precision == Precision::Int8)
    impl_->quantized.predictSample(observation, q);
  else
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
                const std::vector<std::uint16_t>& visits,
                float world[kActions]) { scores(grid, agent, goal, visits, world); };
}

FrameFn Policy::tieFrame() const {
  if (!encoderConfig().canonicalFrame) return {};
  const ObservationEncoder* encoder = &impl_->encoder;
  return [encoder](const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                   const std::vector<std::uint16_t>& visits) {
    return encoder->frame(grid, agent, goal, visits);
  };
}

}  // namespace ompl_dqn::learning
