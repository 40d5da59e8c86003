#include "ompl_dqn/plugin/SamplingSeed.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <stdexcept>
#include <string>

namespace ompl_dqn::plugin {

std::uint32_t samplingSeedFor(std::uint64_t seed) {
  if (seed >= 1 && seed <= kMaxSamplingSeed) return static_cast<std::uint32_t>(seed);
  // SplitMix64's finaliser: nearby seeds land far apart.
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(1 + z % kMaxSamplingSeed);
}

bool seedSampling(std::uint32_t seed) {
  if (seed < 1 || seed > kMaxSamplingSeed)
    throw std::invalid_argument("sampling seed " + std::to_string(seed) + " is outside [1, " +
                                std::to_string(kMaxSamplingSeed) + "]");
  // OMPL reports a seed set after its first generator as an error, although it restarts the sequence the
  // generators made from then on draw from; the caller says what that means instead.
  ompl::msg::noOutputHandler();
  ompl::RNG::setSeed(seed);
  ompl::msg::restorePreviousOutputHandler();
  return ompl::RNG::getSeed() == seed;
}

}  // namespace ompl_dqn::plugin
