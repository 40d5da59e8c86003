#pragma once
// The shipped default model: where plan and benchmark find it when no model file is given.

#include <string>
#include <vector>

namespace ompl_dqn::cli {

/// The places defaultModelFile() looks, in order: $OMPL_DQN_MODEL when it is set (and then nowhere else);
/// the installed copy relative to the running program (BIN/../share/ompl_dqn/models/default.model, so an
/// installed tree can be moved); the copy under the configured install prefix; and, when the program runs
/// from its build tree, the source tree's models/default.model.
std::vector<std::string> defaultModelCandidates();

/// The first of defaultModelCandidates() that is a file. Throws std::runtime_error with one line naming every
/// place it looked and how to make the model (scripts/make_default_model.sh, or ompl_dqn train --output
/// models/default.model).
std::string defaultModelFile();

}  // namespace ompl_dqn::cli
