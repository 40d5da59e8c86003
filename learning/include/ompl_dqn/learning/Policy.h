#pragma once
/// \file Policy.h
/// \brief The trained planner's inference object: how observations are made and the network's weights,
/// evaluated one observation at a time. The planner and every evaluation use it; the trainer exports it
/// (a model file, or a Policy of its network). No Eigen type here: users of the planner's headers need no
/// particular compiler flags.

#include <memory>
#include <string>
#include <vector>

#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/Rollout.h"

namespace ompl_dqn::learning {

template <typename S>
class MlpT;
struct Model;

/// \brief The arithmetic of Policy's forward pass.
enum class Precision {
  Float32,  ///< The network as trained (Mlp::predictSample): the reference and the default.
  /// \brief Int8 weights with per-row scales (QuantizedNetwork): about 1.7 x faster a forward pass, an
  /// opt-in: on the shipped model its success moves by more than the 0.5 points allowed on some map sets.
  Int8
};

/// \brief "float32" or "int8".
const char* precisionName(Precision precision);
/// \brief The Precision named \p name ("float32", "int8"); throws std::invalid_argument otherwise.
Precision parsePrecision(const std::string& name);

/// \brief The largest scale of a model's learned correction (Policy::setCorrectionScale).
inline constexpr double kMaxCorrectionScale = 4.0;

/// \brief A Q-network with its observation encoder, read-only. Holds its own scratch buffers: one Policy per
/// thread (copies are cheap, about the size of the weights).
class Policy {
 public:
  /// \brief Reads a model file (loadModel); throws ModelFileError naming the file and the fault.
  static Policy load(const std::string& file, Precision precision = Precision::Float32);
  /// \brief The model's network and encoder.
  explicit Policy(const Model& model, Precision precision = Precision::Float32);
  /// \brief \p network (as the trainer holds it) with \p encoder; throws std::invalid_argument when the
  /// network's input or output size does not match the encoder's observation or the 8 moves.
  Policy(const MlpT<float>& network, const EncoderConfig& encoder, Precision precision = Precision::Float32);
  Policy(const Policy& other);
  Policy& operator=(const Policy& other);
  Policy(Policy&&) noexcept;
  Policy& operator=(Policy&&) noexcept;
  ~Policy();

  /// \brief The forward pass's arithmetic.
  Precision precision() const;
  /// \brief Switches the forward pass to \p precision (the fp32 weights are kept: switching back is exact).
  void setPrecision(Precision precision);
  /// \brief Scales the learned correction of a model with the window prior (EncoderConfig::windowPrior): the
  /// Q-values become the prior plus \p scale times what the network adds to it (its last layer scaled; 1:
  /// the model as trained, 0: the window prior alone, GridWindow with its visited-cell penalty). Throws
  /// std::invalid_argument for a scale outside [0, 4], or other than 1 on a model without the prior.
  void setCorrectionScale(double scale);
  /// \brief The scale of the learned correction (1 unless set).
  double correctionScale() const;
  /// \brief How observations are made.
  const EncoderConfig& encoderConfig() const;
  /// \brief The encoder.
  const ObservationEncoder& encoder() const;
  /// \brief Cells around the agent an observation reads (window and coarse view).
  int revealRadius() const;
  /// \brief The Q-values of an encoded observation (ObservationEncoder::size() floats), in its frame.
  void qValues(const float* observation, float q[kActions]) const;
  /// \brief The scores of the 8 world moves of the agent at \p agent: the state encoded (in its canonical
  /// frame when the encoder has one), the network's Q-values, mapped back to world moves.
  void scores(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
              const std::vector<std::uint16_t>& visits, float world[kActions]) const;
  /// \brief The plain greedy move (the paper's policy): the argmax of the Q-values in the state's frame
  /// (the lowest action on ties), as a world move.
  int greedyMove(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                 const std::vector<std::uint16_t>& visits) const;
  /// \brief scores() as a rollout's scorer; this Policy must outlive it.
  ActionScorer scorer() const;
  /// \brief The frame the scores are chosen in, for breaking ties (empty without the canonical frame); this
  /// Policy must outlive it.
  FrameFn tieFrame() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ompl_dqn::learning
