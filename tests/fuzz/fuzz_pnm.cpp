// libFuzzer target: PGM and PPM images (P2, P3, P5, P6) as maps. The first byte picks the extension.

#include "FuzzInput.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/Image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string file =
      ompl_dqn::fuzz::writeInput(data[0] % 2 ? "map.ppm" : "map.pgm", data + 1, size - 1);
  try {
    ompl_dqn::maps::readImageMap(file);
  } catch (const ompl_dqn::maps::MapError&) {
  }
  return 0;
}
