// libFuzzer target: OctoMap .bt and .ot files through the projection. The first byte picks the format.
// Any error but ompl_dqn's MapError (a crash, a leak, another exception) is a finding.

#include "FuzzInput.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/OctoMapProjection.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string file = ompl_dqn::fuzz::writeInput(data[0] % 2 ? "map.ot" : "map.bt", data + 1, size - 1);
  ompl_dqn::maps::OctoMapProjection band;
  band.zmin = 0.0;
  band.zmax = 2.0;
  try {
    ompl_dqn::maps::readOctoMap(file, data[0] % 4 < 2 ? ompl_dqn::maps::OctoMapProjection{} : band);
  } catch (const ompl_dqn::maps::MapError&) {
  }
  return 0;
}
