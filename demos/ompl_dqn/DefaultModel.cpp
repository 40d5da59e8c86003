#include "DefaultModel.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace ompl_dqn::cli {

namespace fs = std::filesystem;

namespace {

const char* kEnvironment = "OMPL_DQN_MODEL";
const char* kShippedDir = "ompl_dqn/models";  // under the data directory

// The running program, or "" where /proc/self/exe cannot be read.
fs::path runningProgram() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe;
}

// Whether the absolute path \p file lies under the absolute directory \p dir.
bool isUnder(const fs::path& file, const fs::path& dir) {
  const fs::path rel = file.lexically_normal().lexically_relative(dir.lexically_normal());
  return !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::vector<std::string> shippedModelCandidates(const std::string& name) {
  const std::string file = name + ".model";
  std::vector<std::string> out;
  const fs::path exe = runningProgram();
  if (!exe.empty())
    out.push_back(
        (exe.parent_path() / ".." / OMPL_DQN_INSTALL_DATADIR / kShippedDir / file).lexically_normal());
  const std::string installed = fs::path(OMPL_DQN_INSTALL_FULL_DATADIR) / kShippedDir / file;
  if (std::find(out.begin(), out.end(), installed) == out.end()) out.push_back(installed);
  if (!exe.empty() && isUnder(exe, OMPL_DQN_BUILD_DIR))
    out.push_back(fs::path(OMPL_DQN_SOURCE_MODELS) / file);
  return out;
}

std::vector<std::string> defaultModelCandidates() {
  if (const char* env = std::getenv(kEnvironment); env != nullptr && *env != '\0') return {env};
  return shippedModelCandidates("default");
}

bool isShippedModelName(const std::string& name) {
  return std::find(kShippedModels.begin(), kShippedModels.end(), name) != kShippedModels.end();
}

std::string shippedModelFile(const std::string& name) {
  if (name == "default") return defaultModelFile();
  const std::vector<std::string> places = shippedModelCandidates(name);
  std::error_code ec;
  for (const std::string& p : places)
    if (fs::is_regular_file(p, ec)) return p;
  std::string looked;
  for (const std::string& p : places) looked += (looked.empty() ? "" : ", ") + p;
  throw std::runtime_error("no shipped model '" + name + "': looked in " + looked +
                           "; make it with scripts/make_" + name + "_model.sh or give --model FILE");
}

std::string modelArgument(const std::string& arg) {
  std::error_code ec;
  return isShippedModelName(arg) && !fs::is_regular_file(arg, ec) ? shippedModelFile(arg) : arg;
}

std::string defaultModelFile() {
  const std::vector<std::string> places = defaultModelCandidates();
  for (const std::string& p : places) {
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return p;
  }
  const char* env = std::getenv(kEnvironment);
  const bool fromEnvironment = env != nullptr && *env != '\0';
  std::string looked;
  if (fromEnvironment)
    looked = std::string(kEnvironment) + "=" + env + " (no such file)";
  else
    for (const std::string& p : places) looked += (looked.empty() ? "" : ", ") + p;
  if (!fromEnvironment) looked += " (" + std::string(kEnvironment) + " is unset)";
  throw std::runtime_error("no default model: looked in " + looked +
                           "; make one with scripts/make_default_model.sh (ompl_dqn train --output "
                           "models/default.model) or give --model FILE");
}

}  // namespace ompl_dqn::cli
