// libFuzzer target: the model loader (magic, version, length, encoder, layers, metadata, CRC-32).

#include "FuzzInput.h"
#include "ompl_dqn/learning/ModelFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = ompl_dqn::fuzz::writeInput("net.model", data, size);
  try {
    ompl_dqn::learning::loadModel(file);
  } catch (const ompl_dqn::learning::ModelFileError&) {
  }
  return 0;
}
