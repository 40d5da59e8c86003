#include "ompl_dqn/plugin/SolveTimer.h"

#include <stdexcept>

namespace ompl_dqn::plugin {

namespace ob = ompl::base;

namespace {
const ob::Planner& checked(const ob::PlannerPtr& p) {
  if (!p) throw std::invalid_argument("SolveTimer: no planner to wrap");
  return *p;
}
}  // namespace

SolveTimer::SolveTimer(ob::PlannerPtr planner)
    : ob::Planner(checked(planner).getSpaceInformation(), checked(planner).getName()),
      planner_(std::move(planner)) {
  specs_ = planner_->getSpecs();
  params_.include(planner_->params());
  plannerProgressProperties_ = planner_->getPlannerProgressProperties();
}

ob::PlannerStatus SolveTimer::solve(const ob::PlannerTerminationCondition& ptc) {
  const auto start = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = planner_->solve(ptc);
  lastSolveSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return status;
}

void SolveTimer::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  planner_->setProblemDefinition(pdef);
}

void SolveTimer::clear() {
  ob::Planner::clear();
  planner_->clear();
}

void SolveTimer::clearQuery() {
  ob::Planner::clearQuery();
  planner_->clearQuery();
}

void SolveTimer::setup() {
  ob::Planner::setup();
  planner_->setup();
}

void SolveTimer::checkValidity() { planner_->checkValidity(); }

void SolveTimer::getPlannerData(ob::PlannerData& data) const { planner_->getPlannerData(data); }

}  // namespace ompl_dqn::plugin
