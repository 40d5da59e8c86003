#pragma once
/// \file ObservationEncoder.h
/// \brief The observation: independent of the map's size, so one model serves every map.

#include <cstdint>
#include <vector>

#include "ompl_dqn/learning/GridMdp.h"

namespace ompl_dqn::learning {

/// \brief The window prior's visited-cell penalty, cells per visit (GridWindow's strongest setting).
inline constexpr double kPriorVisitedPenalty = 0.5;
/// \brief The window prior's lowest value, cells.
inline constexpr float kPriorFloor = 8.0f;

/// \brief The largest EncoderConfig::visitCap.
inline constexpr int kMaxVisitCap = 64;

/// \brief What the encoder puts in an observation. Stored inside the model file.
struct EncoderConfig {
  /// \brief Window radius R: a (2R+1) x (2R+1) egocentric window of occupancy (out of bounds = obstacle).
  int radius{4};
  /// \brief A second window channel: 1 where the cell was already visited in this episode.
  bool visitedChannel{true};
  /// \brief Visits at which the visited channel saturates: a cell visited n times reads min(n, visitCap) /
  /// visitCap (1: the binary channel, 1 where visited). Above 1 the network sees how often a cell was
  /// entered, as the window prior's visited penalty and the visit-charging labels do, so that it can tell a
  /// loop it is caught in from a first pass.
  int visitCap{1};
  /// \brief Distance in cells at which the goal-distance feature saturates at 1.
  double distanceScale{32.0};
  /// \brief A coarse view of a larger area: (2 * coarseRadius + 1)^2 blocks of coarseBlock x coarseBlock
  /// cells centred on the agent's block, each the fraction of its cells that are blocked (0: no coarse view).
  int coarseRadius{0};
  /// \brief Cells a side of one coarse block.
  int coarseBlock{5};
  /// \brief With the coarse view: a second coarse channel, each block's mean visited-channel value (with
  /// visitCap 1, the fraction of its cells the rollout has entered), so that the policy sees where it has
  /// already been beyond its window, as the window search and the window's visited channel cannot.
  bool coarseVisited{false};
  /// \brief Encode in the canonical frame: the window, the visited channel, the coarse view and the goal
  /// vector are rotated/reflected so that the goal lies in the octant dx >= dy >= 0 (GridSymmetry.h); the
  /// network's outputs are then the canonical frame's actions, mapped back with scoresToWorld(). On an octant
  /// border, where two symmetries qualify, the one whose view (occupancy, then visited, then coarse views, in
  /// encoding order) is lexicographically smaller is taken, so that the policy is exactly equivariant
  /// (ObservationEncoder::frame). Needs an odd coarseBlock when the coarse view is on.
  bool canonicalFrame{false};
  /// \brief The window prior: 8 more values, one per action (in the frame), the scores of the window control
  /// GridWindow (WindowSearch.h: Dijkstra inside the same window, octile distance on to the goal, visited
  /// cells penalised by kPriorVisitedPenalty) relative to the best move, in cells (0 for the best, at least
  /// -kPriorFloor, -kPriorFloor for a move that collides or leads nowhere). The network adds them to its
  /// outputs (Mlp::setInputSkip), so that it learns a correction of the window search from the rest of its
  /// view: what the window alone allows is where it starts.
  bool windowPrior{false};
  /// \brief The window prior's search radius, at most the window's (0: the window's, radius): a smaller
  /// search is a cheaper prior (1: each move's step, visited penalty and octile distance on, GridGreedy's
  /// scores with GridWindow's penalty).
  int priorRadius{0};
  /// \brief The radius the window prior searches (priorRadius, or radius when it is 0).
  int priorSearchRadius() const { return priorRadius > 0 ? priorRadius : radius; }
  /// \brief Throws std::invalid_argument naming the option.
  void validate() const;
  /// \brief Length of the observation vector: windows, the coarse view (blocked, then visited), goal dx/d,
  /// dy/d and min(d / distanceScale, 1), then the window prior's 8 values.
  int size() const;
  /// \brief Index of the window prior's first value in the observation (-1 without it).
  int priorOffset() const { return windowPrior ? size() - kActions : -1; }
  /// \brief Same fields.
  friend bool operator==(const EncoderConfig& a, const EncoderConfig& b) {
    return a.radius == b.radius && a.visitedChannel == b.visitedChannel && a.visitCap == b.visitCap &&
           a.distanceScale == b.distanceScale && a.coarseRadius == b.coarseRadius &&
           a.coarseBlock == b.coarseBlock && a.coarseVisited == b.coarseVisited &&
           a.canonicalFrame == b.canonicalFrame && a.windowPrior == b.windowPrior &&
           a.priorRadius == b.priorRadius;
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
  /// \brief Writes the observation of (agent, goal, visits) on \p grid into \p out (size() floats), in the
  /// frame() of the state; returns that frame's symmetry (0, the identity, without canonicalFrame).
  int encode(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
             const std::vector<std::uint16_t>& visits, float* out) const;
  /// \brief encode() of the MDP's current state.
  int encode(const GridMdp& mdp, float* out) const {
    return encode(mdp.grid(), mdp.agent(), mdp.goal(), mdp.visits(), out);
  }
  /// \brief The symmetry of the frame the state is encoded in: 0 without canonicalFrame; else the one of
  /// canonicalSymmetries(goal - agent) whose view is lexicographically smallest (the lowest on equal views).
  /// Equivariant: on the map transformed by a symmetry T the views compared are the same, so the same
  /// canonical observation is encoded (only a view that some reflection leaves unchanged, with the goal on
  /// that reflection's axis, can be encoded with either of two symmetries).
  int frame(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
            const std::vector<std::uint16_t>& visits) const;

 private:
  // -1, 0, 1 as the view in symmetry s's frame is lexicographically below, equal to, above t's.
  int compareViews(const maps::OccupancyGrid& grid, maps::Cell agent,
                   const std::vector<std::uint16_t>& visits, int s, int t) const;
  // The window prior of the state, in \p frame, into out[0, 8).
  void writePrior(const maps::OccupancyGrid& grid, maps::Cell agent, maps::Cell goal,
                  const std::vector<std::uint16_t>& visits, int frame, float* out) const;
  EncoderConfig config_;
  int size_;
};

}  // namespace ompl_dqn::learning
