// libFuzzer target: MovingAI .map and .scen files. The first byte picks the format.

#include "FuzzInput.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/MovingAI.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const bool scen = data[0] % 2;
  const std::string file = ompl_dqn::fuzz::writeInput(scen ? "map.scen" : "map.map", data + 1, size - 1);
  try {
    if (scen)
      ompl_dqn::maps::readMovingAIScenarios(file);
    else
      ompl_dqn::maps::readMovingAIMap(file);
  } catch (const ompl_dqn::maps::MapError&) {
  }
  return 0;
}
