#pragma once
// The shipped default model: where plan and benchmark find it when no model file is given.

#include <array>
#include <string>
#include <vector>

namespace ompl_dqn::cli {

/// The models the package ships (models/NAME.model): the default general planner, and the fast one without
/// the window prior (scripts/make_fast_model.sh).
inline const std::array<std::string, 2> kShippedModels{"default", "fast"};

/// Where the shipped model \p name may be, in order: the installed copy relative to the running program
/// (BIN/../share/ompl_dqn/models/NAME.model, so an installed tree can be moved); the copy under the
/// configured install prefix; and, when the program runs from its build tree, the source tree's
/// models/NAME.model.
std::vector<std::string> shippedModelCandidates(const std::string& name);

/// Whether \p name is one of kShippedModels.
bool isShippedModelName(const std::string& name);

/// The file of the shipped model \p name (one of kShippedModels; for "default", defaultModelFile()): the
/// first of shippedModelCandidates(name) that is a file. Throws std::runtime_error naming the places it
/// looked.
std::string shippedModelFile(const std::string& name);

/// A --model argument as a file: the argument itself when it is a regular file or not the name of a shipped
/// model, else shippedModelFile(arg).
std::string modelArgument(const std::string& arg);

/// The places defaultModelFile() looks, in order: $OMPL_DQN_MODEL when it is set (and then nowhere else),
/// else shippedModelCandidates("default").
std::vector<std::string> defaultModelCandidates();

/// The first of defaultModelCandidates() that is a file. Throws std::runtime_error with one line naming every
/// place it looked and how to make the model (scripts/make_default_model.sh, or ompl_dqn train --output
/// models/default.model).
std::string defaultModelFile();

}  // namespace ompl_dqn::cli
