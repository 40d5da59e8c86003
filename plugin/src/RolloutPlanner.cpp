#include "ompl_dqn/plugin/RolloutPlanner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <typeinfo>

#include "CheckedParam.h"
#include "QueryEndpoints.h"
#include "ompl_dqn/learning/Experiment.h"
#include "ompl_dqn/plugin/GridMotionValidator.h"
#include "ompl_dqn/plugin/GridSetup.h"

namespace ompl_dqn::plugin {

namespace ob = ompl::base;

RolloutPlanner::RolloutPlanner(const ob::SpaceInformationPtr& si, const std::string& name)
    : ob::Planner(si, name) {
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = false;
  specs_.directed = false;
  declareCheckedParam<int>(params_, "max_steps", this, &RolloutPlanner::setMaxSteps,
                           &RolloutPlanner::getMaxSteps, "0:1:1000000");
  declareCheckedParam<bool>(params_, "mask_invalid", this, &RolloutPlanner::setMaskInvalid,
                            &RolloutPlanner::getMaskInvalid, "0,1");
  declareCheckedParam<bool>(params_, "avoid_revisits", this, &RolloutPlanner::setAvoidRevisits,
                            &RolloutPlanner::getAvoidRevisits, "0,1");
  declareCheckedParam<std::string>(params_, "fallback", this, &RolloutPlanner::setFallback,
                                   &RolloutPlanner::getFallback, "none,search");
  declareCheckedParam<double>(params_, "fallback_weight", this, &RolloutPlanner::setFallbackWeight,
                              &RolloutPlanner::getFallbackWeight, "1.:0.1:10.");
  declareCheckedParam<double>(params_, "detour_limit", this, &RolloutPlanner::setDetourLimit,
                              &RolloutPlanner::getDetourLimit, "0.:0.1:100.");
  declareCheckedParam<int>(params_, "shorten_band", this, &RolloutPlanner::setShortenBand,
                           &RolloutPlanner::getShortenBand, "0:1:64");
  declareCheckedParam<double>(params_, "cell_size", this, &RolloutPlanner::setCellSize,
                              &RolloutPlanner::getCellSize, "0.:0.01:100.");
}

void RolloutPlanner::setMaxSteps(int steps) {
  if (steps < 0) throw ompl::Exception(getName(), "max_steps must be >= 0 (0: automatic)");
  options_.maxSteps = steps;
}

void RolloutPlanner::setFallback(const std::string& fallback) {
  if (fallback != "none" && fallback != "search")
    throw ompl::Exception(getName(), "fallback must be none or search, got '" + fallback + "'");
  options_.fallback = fallback == "search";
}

void RolloutPlanner::setFallbackWeight(double weight) {
  if (!(weight >= 1.0) || !std::isfinite(weight))
    throw ompl::Exception(getName(), "fallback_weight must be >= 1 (1: optimal)");
  options_.fallbackWeight = weight;
}

void RolloutPlanner::setDetourLimit(double limit) {
  if (!std::isfinite(limit) || !(limit == 0.0 || limit >= 1.0))
    throw ompl::Exception(getName(), "detour_limit must be 0 (none) or >= 1");
  options_.detourLimit = limit;
}

void RolloutPlanner::setShortenBand(int band) {
  if (band < 0 || band > 64) throw ompl::Exception(getName(), "shorten_band must be in [0, 64] (0: off)");
  shortenBand_ = band;
}

void RolloutPlanner::setCellSize(double size) {
  if (!(size > 0.0) || !std::isfinite(size)) throw ompl::Exception(getName(), "cell_size must be positive");
  cellSize_ = size;
  lazy_.reset();
}

void RolloutPlanner::setup() {
  ob::Planner::setup();
  const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si_->getStateSpace().get());
  if (space == nullptr || space->getDimension() != 2)
    throw ompl::Exception(getName(), "needs a 2D RealVectorStateSpace");
  // The rollout's, the fallback's and the shortening's buffers are sized here, outside the time limit (a
  // grid from a foreign checker grows them in its first solve).
  if (const GridStateValidityChecker* c = gridChecker(*si_)) {
    workspace_.reserve(c->grid().size(), options_.fallback);
    if (shortenBand_ > 0) search_.reserve(c->grid());
  }
}

void RolloutPlanner::clear() {
  ob::Planner::clear();
  lastPath_.reset();
  last_ = {};
  rolloutLength_ = 0.0;
  lazy_.reset();
}

const maps::OccupancyGrid* RolloutPlanner::cells() {
  // The cells asked of one checker say nothing of another: a checker set since (a grid checker, or another
  // foreign one) drops them.
  const ob::StateValidityCheckerPtr& checker = si_->getStateValidityChecker();
  if (lazy_ && lazyChecker_.lock() != checker) lazy_.reset();
  if (const GridStateValidityChecker* c = gridChecker(*si_)) return &c->grid();
  if (!lazy_) {
    const ob::RealVectorBounds& b = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    const double w = std::max(1.0, std::ceil((b.high[0] - b.low[0]) / cellSize_ - 1e-9));
    const double h = std::max(1.0, std::ceil((b.high[1] - b.low[1]) / cellSize_ - 1e-9));
    if (!(w * h <= static_cast<double>(kMaxLazyCells))) {  // also NaN bounds
      OMPL_ERROR(
          "%s: the state space's bounds span %.6g x %.6g cells of cell_size %g m, more than the %lld "
          "cells allowed: raise cell_size",
          getName().c_str(), w, h, cellSize_, static_cast<long long>(kMaxLazyCells));
      return nullptr;
    }
    lazy_ =
        std::make_shared<maps::OccupancyGrid>(static_cast<int>(w), static_cast<int>(h), cellSize_,
                                              maps::WorldPoint{b.low[0], b.low[1]}, maps::CellState::Unknown);
    lazyChecker_ = checker;
  }
  return lazy_.get();
}

ob::PlannerStatus RolloutPlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  checkValidity();
  lastPath_.reset();
  last_ = {};
  rolloutLength_ = 0.0;
  const ob::State* start = nullptr;
  ob::ScopedState<> goal(si_);
  if (const auto fault = detail::readEndpoints(*this, start, goal)) return *fault;
  const maps::OccupancyGrid* cellsOrNone = cells();
  if (cellsOrNone == nullptr) return ob::PlannerStatus::ABORT;
  const maps::OccupancyGrid& grid = *cellsOrNone;
  const maps::WorldPoint ws = toWorld(start), wg = toWorld(goal.get());
  const maps::Cell sc = grid.worldToCell(ws), gc = grid.worldToCell(wg);

  // Cells asked of a foreign validity checker, at their centres, when the rollout first needs them.
  ob::ScopedState<> probe(si_);
  const auto reveal = [&](maps::Cell c, int radius) {
    if (!lazy_) return;
    for (int y = c.y - radius; y <= c.y + radius; ++y)
      for (int x = c.x - radius; x <= c.x + radius; ++x) {
        if (!lazy_->inBounds(x, y) || lazy_->at(x, y) != maps::CellState::Unknown) continue;
        const maps::WorldPoint p = lazy_->cellCenter({x, y});
        probe[0] = p.x;
        probe[1] = p.y;
        lazy_->set(x, y, si_->isValid(probe.get()) ? maps::CellState::Free : maps::CellState::Occupied);
      }
  };
  if (!grid.inBounds(sc) || !si_->isValid(start) || (!lazy_ && !grid.isFree(sc))) {
    OMPL_ERROR("%s: the start state is outside the grid or on a blocked cell", getName().c_str());
    return ob::PlannerStatus::INVALID_START;
  }
  if (!grid.inBounds(gc) || !si_->isValid(goal.get()) || (!lazy_ && !grid.isFree(gc))) {
    OMPL_ERROR("%s: the goal state is outside the grid or on a blocked cell", getName().c_str());
    return ob::PlannerStatus::INVALID_GOAL;
  }
  if (lazy_) {  // the endpoints' own cells are free: their exact states are valid
    lazy_->set(sc, maps::CellState::Free);
    lazy_->set(gc, maps::CellState::Free);
  }

  const learning::ActionScorer policy = scorer();
  const int radius = std::max(1, revealRadius());
  const learning::ActionScorer scored = [&](const maps::OccupancyGrid& g, maps::Cell agent, maps::Cell target,
                                            const std::vector<std::uint16_t>& visits,
                                            float s[learning::kActions]) {
    reveal(agent, radius);
    policy(g, agent, target, visits, s);
  };
  const auto toPath = [&](std::size_t count, bool toGoal) {
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_, start);
    ob::ScopedState<> s(si_);
    for (std::size_t i = 1; i < count; ++i) {
      const maps::WorldPoint p = (toGoal && i + 1 == count) ? wg : grid.cellCenter(last_.path[i]);
      s[0] = p.x;
      s[1] = p.y;
      path->append(s.get());
    }
    if (toGoal && count == 1) path->append(goal.get());
    return path;
  };
  // Between cell centres GridMotionValidator accepts exactly the moves the grid allows (its no-corner-cutting
  // rule), the only moves a rollout, its fallback and the shortening make: where it checks this very grid,
  // only the segments from the start state and to the goal state, which need not be centres, are asked. Not
  // for a class derived from it, whose own checks (a footprint, no-go zones) a move may fail.
  const ob::MotionValidator* validator = si_->getMotionValidator().get();
  const auto* exact = validator != nullptr && typeid(*validator) == typeid(GridMotionValidator)
                          ? static_cast<const GridMotionValidator*>(validator)
                          : nullptr;
  const bool centresValid = !lazy_ && exact != nullptr && &exact->checker().grid() == &grid;
  learning::RolloutOptions options = options_;
  options.tieFrame = tieFrame();
  // The fallback asks the scorer (which reveals the window) only at ties: it reveals each cell's neighbours.
  if (lazy_) options.beforeExpanding = [&](maps::Cell c) { reveal(c, 1); };
  // With a foreign checker a move between valid cell centres can still be invalid: block its cell and retry.
  for (int attempt = 0; attempt < 32; ++attempt) {
    last_ = learning::rollout(
        grid, sc, gc, scored, options, [&] { return ptc(); }, workspace_);
    if (!last_.reached) break;
    rolloutLength_ = learning::pathLength(last_.path) * grid.resolution();
    if (shortenBand_ > 0) {
      maps::SearchResult shorter = search_.astarWithin(grid, last_.path, shortenBand_, [&] { return ptc(); });
      if (shorter.solved()) last_.path = std::move(shorter.path);
    }
    lastPath_ = toPath(last_.path.size(), true);
    std::size_t bad = 0;
    const std::size_t states = lastPath_->getStateCount();
    for (std::size_t i = 1; i < states && bad == 0; ++i)
      if ((!centresValid || i == 1 || i + 1 == states) &&
          !si_->checkMotion(lastPath_->getState(i - 1), lastPath_->getState(i)))
        bad = i;
    if (bad == 0) break;
    if (!lazy_ || last_.path[bad] == gc) {
      last_.reached = false;
      break;
    }
    lazy_->set(last_.path[bad], maps::CellState::Occupied);
    lastPath_.reset();
  }
  if (last_.reached) {
    pdef_->addSolutionPath(lastPath_, false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  const auto closest = std::find(last_.path.begin(), last_.path.end(), last_.closest);
  const std::size_t count = static_cast<std::size_t>(closest - last_.path.begin()) + 1;
  if (last_.stopped && count == 1) return ob::PlannerStatus::TIMEOUT;
  lastPath_ = toPath(count, false);
  const maps::WorldPoint end = grid.cellCenter(last_.path[count - 1]);
  pdef_->addSolutionPath(lastPath_, true, std::hypot(end.x - wg.x, end.y - wg.y), getName());
  return ob::PlannerStatus::APPROXIMATE_SOLUTION;
}

void RolloutPlanner::getPlannerData(ob::PlannerData& data) const {
  ob::Planner::getPlannerData(data);
  data.properties["steps INTEGER"] = std::to_string(last_.steps);
  data.properties["masked moves INTEGER"] = std::to_string(last_.maskedMoves);
  data.properties["revisits INTEGER"] = std::to_string(last_.revisits);
  data.properties["fallback used BOOLEAN"] = last_.fallbackUsed ? "1" : "0";
  data.properties["stopped BOOLEAN"] = last_.stopped ? "1" : "0";
  data.properties["expansions INTEGER"] = std::to_string(last_.expansions);
  data.properties["scored expansions INTEGER"] = std::to_string(last_.scoredExpansions);
  data.properties["rollout length REAL"] = std::to_string(rolloutLength_);
  if (!lastPath_) return;
  const std::vector<ob::State*>& states = lastPath_->getStates();
  std::vector<unsigned int> ids;
  for (const ob::State* st : states) ids.push_back(data.addVertex(ob::PlannerDataVertex(st)));
  data.markStartState(states.front());
  if (last_.reached) data.markGoalState(states.back());
  for (std::size_t i = 1; i < ids.size(); ++i) data.addEdge(ids[i - 1], ids[i]);
}

}  // namespace ompl_dqn::plugin
