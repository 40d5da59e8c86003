#pragma once
/// \file ModelFile.h
/// \brief The model file: a versioned binary with magic, version, length, encoder configuration, layer
/// shapes, weights, training metadata and a CRC-32.

#include <map>
#include <stdexcept>
#include <string>

#include "ompl_dqn/learning/Mlp.h"
#include "ompl_dqn/learning/ObservationEncoder.h"

namespace ompl_dqn::learning {

/// \brief A fault in a model or checkpoint file; the message names the file and the fault.
class ModelFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// \brief A trained policy: what DQNPlanner needs.
struct Model {
  EncoderConfig encoder;                        ///< How observations are made.
  Mlp network;                                  ///< Q-network: observation -> 8 action values (its head too).
  std::map<std::string, std::string> metadata;  ///< Training options and results, as text.
};

/// \brief Current format version.
inline constexpr std::uint32_t kModelVersion = 8;  // 2: coarse view; 3: canonical frame; 4: window prior;
                                                   // 5: network head (plain or dueling); 6: visit cap;
                                                   // 7: coarse visited channel; 8: prior radius
/// \brief Oldest version read (version 2 files load with canonicalFrame = false, versions before 4 with
/// windowPrior = false, before 5 with the plain head, before 6 with visitCap = 1, before 7 with
/// coarseVisited = false, before 8 with priorRadius = 0).
inline constexpr std::uint32_t kOldestModelVersion = 2;

/// \brief The loader's limits: layers of a network, and rows or columns of one layer.
inline constexpr std::uint32_t kMaxLayers = 64;
inline constexpr std::uint32_t kMaxLayerWidth = 65536;

/// \brief Writes \p model to \p file atomically.
void saveModel(const Model& model, const std::string& file);
/// \brief Reads a model; throws ModelFileError naming the file and the fault (not a model file, wrong
/// version, truncated, checksum mismatch, inconsistent shapes).
Model loadModel(const std::string& file);

}  // namespace ompl_dqn::learning
