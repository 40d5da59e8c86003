#pragma once
/// \file DQNPlanner.h
/// \brief The learned planner: a trained Q-network rolled out greedily, as an ompl::base::Planner.

#include <memory>
#include <string>
#include <vector>

#include "ompl_dqn/learning/Policy.h"
#include "ompl_dqn/plugin/RolloutPlanner.h"

namespace ompl_dqn::plugin {

/// \brief Deep Q-network planner after "Deep Q network algorithm based on sample screening" (the paper in
/// shared/paper.md): each step takes the move of highest Q-value for the egocentric observation, under the
/// safeguards of RolloutPlanner. The model (a file written by `ompl_dqn train`) is loaded once, when the
/// `model` parameter is set, and kept by clear().
class DQNPlanner : public RolloutPlanner {
 public:
  /// \brief Planner named "DQN" without a model (set one before setup()).
  explicit DQNPlanner(const ompl::base::SpaceInformationPtr& si, const std::string& name = "DQN");
  /// \brief Loads the model file; throws ompl::Exception naming the file and the fault.
  void setModel(const std::string& file);
  /// \brief The model file.
  const std::string& getModel() const { return modelFile_; }
  /// \brief The forward pass's arithmetic: "float32" (the default, the network as trained) or "int8"
  /// (QuantizedNetwork, faster, an opt-in); throws ompl::Exception on another name.
  void setPrecision(const std::string& precision);
  /// \brief "int8" or "float32".
  std::string getPrecision() const { return learning::precisionName(precision_); }
  /// \brief Scales the model's learned correction of its window prior (learning::Policy::setCorrectionScale:
  /// 1, the default, is the model as trained; 0 is the window prior alone); throws ompl::Exception outside
  /// [0, 4], or when the loaded model has no window prior and the scale is not 1. Kept when the model
  /// changes (a model without the window prior is then refused unless the scale is 1).
  void setCorrectionScale(double scale);
  /// \brief The scale of the learned correction.
  double getCorrectionScale() const { return correctionScale_; }
  /// \brief As RolloutPlanner::setup(), and throws ompl::Exception when no model is loaded.
  void setup() override;

 protected:
  learning::ActionScorer scorer() override;
  int revealRadius() const override;
  learning::FrameFn tieFrame() const override;

 private:
  // \p scale to \p policy; throws ompl::Exception for a model without the window prior and a scale other
  // than 1.
  void applyCorrectionScale(learning::Policy& policy, double scale) const;

  std::string modelFile_;
  learning::Precision precision_{learning::Precision::Float32};
  double correctionScale_{1.0};
  std::unique_ptr<learning::Policy> policy_;
};

}  // namespace ompl_dqn::plugin
