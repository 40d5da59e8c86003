// libFuzzer target: ROS map_server YAML and the image it names. The input is the YAML text, optionally
// followed by "\n%%\n" and the bytes of map.pgm; without the separator a valid 4 x 3 map.pgm is used.

#include <string>

#include "FuzzInput.h"
#include "ompl_dqn/maps/Errors.h"
#include "ompl_dqn/maps/RosMap.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t cut = input.find("\n%%\n");
  const std::string yaml = input.substr(0, cut);
  const std::string image = cut == std::string::npos
                                ? std::string("P2\n4 3\n255\n0 255 255 0\n255 255 0 255\n0 0 255 255\n")
                                : input.substr(cut + 4);
  ompl_dqn::fuzz::writeInput("map.pgm", reinterpret_cast<const std::uint8_t*>(image.data()), image.size());
  const std::string file =
      ompl_dqn::fuzz::writeInput("map.yaml", reinterpret_cast<const std::uint8_t*>(yaml.data()), yaml.size());
  try {
    ompl_dqn::maps::readRosMap(file);
  } catch (const ompl_dqn::maps::MapError&) {
  }
  return 0;
}
