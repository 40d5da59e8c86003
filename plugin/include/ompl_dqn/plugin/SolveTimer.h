#pragma once
/// \file SolveTimer.h
/// \brief A planner decorator that times the wrapped planner's own solve(), without the benchmark harness.
///
/// ompl::tools::Benchmark times each run around Planner::solve(fn, checkInterval), which builds a
/// PlannerTerminationCondition that starts a checking thread before the planner runs and joins it after: tens
/// of microseconds on every run and up to a sleep slice when the run outlasts the thread's start. A
/// SolveTimer measures only the wrapped planner's solve(ptc) with a steady clock, so that planners that
/// finish in microseconds can be compared by what they do.

#include <ompl/base/Planner.h>

#include <chrono>

namespace ompl_dqn::plugin {

/// \brief Forwards everything to another planner and records how long its solve() took. It carries the
/// wrapped planner's name, specs, parameters and progress properties, so that OMPL's Benchmark logs the run
/// as the wrapped planner's.
class SolveTimer : public ompl::base::Planner {
 public:
  /// \brief Wraps \p planner (not null).
  explicit SolveTimer(ompl::base::PlannerPtr planner);

  /// \brief The wrapped planner's solve(), timed.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// \brief Forwarded.
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  /// \brief Forwarded.
  void clear() override;
  /// \brief Forwarded.
  void clearQuery() override;
  /// \brief Forwarded.
  void setup() override;
  /// \brief Forwarded.
  void checkValidity() override;
  /// \brief The wrapped planner's data.
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// \brief Seconds the last solve() took inside the wrapped planner (0 before the first).
  double lastSolveSeconds() const { return lastSolveSeconds_; }
  /// \brief The wrapped planner.
  const ompl::base::PlannerPtr& wrapped() const { return planner_; }

 private:
  ompl::base::PlannerPtr planner_;
  double lastSolveSeconds_{0.0};
};

}  // namespace ompl_dqn::plugin
