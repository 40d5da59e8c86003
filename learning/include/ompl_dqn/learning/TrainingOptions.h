#pragma once
/// \file TrainingOptions.h
/// \brief Every option of a training run, declared once: its command-line name, the TrainerConfig field it
/// sets, its range, its help, its metadata key and the paper's value. The parser of `ompl_dqn train`, the
/// range checks of TrainerConfig::validate, describeConfig (the model's metadata and the checkpoint's
/// fingerprint) and TrainerConfig::paper() are all derived from this table.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ompl_dqn/learning/TrainerConfig.h"

namespace ompl_dqn::learning {

/// \brief Bounds of a training run that are not fields' natural limits.
inline constexpr int kMaxTrainingWorldSide = 1024;             ///< Cells a side of a random training world.
inline constexpr int kMaxGeneralSide = 128;                    ///< --max-size of the general map set.
inline constexpr int kMaxFamilyPool = 2000;                    ///< Generated maps of the general map set.
inline constexpr int kMaxTrainingRefine = 4;                   ///< --refine-max of the general map set.
inline constexpr int kMaxHiddenLayers = 16;                    ///< Hidden layers of the network.
inline constexpr int kMaxHiddenWidth = 4096;                   ///< Units of one hidden layer.
inline constexpr double kMaxReplayBytes = 4.0 * (1ull << 30);  ///< Memory of the replay buffer.

/// \brief One option.
struct TrainingOption {
  std::string name;                  ///< Command-line name (--name).
  std::string group;                 ///< Section of --help.
  std::string help;                  ///< Help text, with the range or the choices.
  bool isSwitch{false};              ///< A flag without a value (true when given).
  bool repeatable{false};            ///< May be given several times (each value is set in turn).
  std::optional<std::string> paper;  ///< The paper's value, as command-line text (none: not the paper's).
  /// \brief The value in \p config as command-line text (the default shown by --help).
  std::function<std::string(const TrainerConfig&)> show;
  /// \brief Parses \p text into \p config; throws std::invalid_argument "--name must be ..., got '...'".
  std::function<void(TrainerConfig&, const std::string&)> set;
  /// \brief The (metadata key, value) pairs of the option (empty: not part of the run's fingerprint).
  std::function<std::vector<std::pair<std::string, std::string>>(const TrainerConfig&)> describe;
  /// \brief The metadata key of the value when another option's describe writes it (--max-size: max_side,
  /// written by --map-set), so that a checkpoint's differences name this option; empty otherwise.
  std::string describedAs;
};

/// \brief The table, in the order of the model's metadata and --help.
const std::vector<TrainingOption>& trainingOptions();

/// \brief Throws std::invalid_argument naming the option when a value of \p config is outside its range.
void checkOptionRanges(const TrainerConfig& config);

}  // namespace ompl_dqn::learning
