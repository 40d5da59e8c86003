#pragma once
// Hindsight relabelling: a failed episode's actions replayed with its final cell as the goal, stored as
// further transitions. Not installed.

#include <vector>

#include "ompl_dqn/learning/ExactCost.h"
#include "ompl_dqn/learning/GridMdp.h"
#include "ompl_dqn/learning/ObservationEncoder.h"
#include "ompl_dqn/learning/Replay.h"
#include "ompl_dqn/maps/OccupancyGrid.h"

namespace ompl_dqn::learning {

// Replays the world \p actions from \p start on \p grid with \p end as the goal and stores the n-step
// transitions, each in the frame its state is encoded in; with \p labels, labelled towards \p end (with the
// visited-cell penalty \p labelVisitPenalty, OptimalMoveLabels::at).
void storeHindsight(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell end,
                    const std::vector<int>& actions, const MdpConfig& mdp, int nStep,
                    const ObservationEncoder& encoder, TransitionStore& store, OptimalMoveLabels* labels,
                    double labelVisitPenalty);

}  // namespace ompl_dqn::learning
