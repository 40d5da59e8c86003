#pragma once
/// \file ObservationEncoder.h
/// \brief The observation: independent of the map's size, so one model serves every map.

#include <cstdint>
#include <vector>

#include "ompl_dqn/learning/GridMdp.h"

namespace ompl_dqn::learning {

/// \brief What the encoder puts in an observation. Stored inside the model file.
struct EncoderConfig {
  /// \brief Window radius R: a (2R+1) x (2R+1) egocentric window of occupancy (out of bounds = obstacle).
  int radius{4};
  /// \brief A second window channel: 1 where the cell was already visited in this episode.
  bool visitedChannel{true};
  /// \brief Distance in cells at which the goal-distance feature saturates at 1.
  double distanceScale{32.0};
  /// \brief A coarse view of a larger area: (2 * coarseRadius + 1)^2 blocks of coarseBlock x coarseBlock
  /// cells centred on the agent's block, each the fraction of its cells that are blocked (0: no coarse view).
  int coarseRadius{0};
  /// \brief Cells a side of one coarse block.
  int coarseBlock{5};
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
  /// \brief Length of the observation vector: windows, the coarse view, then goal dx/d, dy/d and
  /// min(d / distanceScale, 1).
  int size() const;
  /// \brief Same fields.
  friend bool operator==(const EncoderConfig& a, const EncoderConfig& b) {
    return a.radius == b.radius && a.visitedChannel == b.visitedChannel &&
           a.distanceScale == b.distanceScale && a.coarseRadius == b.coarseRadius &&
           a.coarseBlock == b.coarseBlock;
  }
};

/// \brief Encodes MDP states as float vectors of EncoderConfig::size().
class ObservationEncoder {
 public:
  /// \brief Validates \p config.
  explicit ObservationEncoder(const EncoderConfig& config = {});
  /// \brief The configuration.
  const EncoderConfig& config() const { return config_; }
  /// \brief Observation length.
  int size() const { return size_; }
  /// \brief Writes the observation of (agent, goal, visits) on \p grid into \p out (size() floats).
  void encode(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
              const std::vector<std::uint16_t>& visits, float* out) const;
  /// \brief encode() of the MDP's current state.
  void encode(const GridMdp& mdp, float* out) const {
    encode(mdp.grid(), mdp.agent(), mdp.goal(), mdp.visits(), out);
  }

 private:
  EncoderConfig config_;
  int size_;
};

}  // namespace ompl_dqn::learning
