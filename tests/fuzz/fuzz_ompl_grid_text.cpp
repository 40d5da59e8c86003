// libFuzzer target: OMPL's grid text problems (discretization, start, end, environment).

#include "FuzzInput.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/OmplGridText.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file = ompl_dqn::fuzz::writeInput("problem.txt", data, size);
  try {
    ompl_dqn::maps::readOmplGridText(file);
  } catch (const ompl_dqn::maps::MapError&) {
  }
  return 0;
}
