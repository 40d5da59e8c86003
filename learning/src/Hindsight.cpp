#include "Hindsight.h"

#include <utility>

#include "ompl_dqn/learning/GridSymmetry.h"
#include "ompl_dqn/learning/NStepReturns.h"
#include "ompl_dqn/learning/Screening.h"

namespace ompl_dqn::learning {

void storeHindsight(const maps::OccupancyGrid& grid, maps::Cell start, maps::Cell end,
                    const std::vector<int>& actions, const MdpConfig& mdp, int nStep,
                    const ObservationEncoder& encoder, TransitionStore& store, OptimalMoveLabels* labels,
                    double labelVisitPenalty) {
  std::vector<float> obs(static_cast<std::size_t>(encoder.size())), next(obs.size());
  GridMdp h(grid, start, end, mdp);
  NStepReturns returns(nStep, mdp.gamma);
  if (labels) labels->reset(grid, end);
  int frame = encoder.encode(h, obs.data());
  for (std::size_t k = 0; k < actions.size() && !h.done(); ++k) {
    const std::uint8_t code = screeningCode(grid, h.agent(), frame);
    const MoveLabel label =
        labels ? labels->at(h.agent(), frame, h.visits(), labelVisitPenalty) : MoveLabel{};
    const int action = applySymmetryToAction(frame, actions[k]);
    const StepResult r = h.step(actions[k]);
    const int nextFrame = encoder.encode(h, next.data());
    returns.add(store, obs.data(), action, r.reward, code, labels ? &label : nullptr, next.data(), r.terminal,
                h.done() || k + 1 == actions.size());
    std::swap(obs, next);
    frame = nextFrame;
  }
}

}  // namespace ompl_dqn::learning
