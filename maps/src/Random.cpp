#include "ompl_dqn/maps/Random.h"

namespace ompl_dqn::maps {

namespace {
__extension__ typedef unsigned __int128 Wide;  // GCC/Clang's 128-bit integer
}  // namespace

std::uint64_t uniformBelow(Rng& rng, std::uint64_t n) {
  // Lemire's multiply-and-shift with rejection (2019): exactly uniform, no division on the common path.
  Wide m = static_cast<Wide>(rng()) * n;
  auto low = static_cast<std::uint64_t>(m);
  if (low < n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (low < threshold) {
      m = static_cast<Wide>(rng()) * n;
      low = static_cast<std::uint64_t>(m);
    }
  }
  return static_cast<std::uint64_t>(m >> 64);
}

}  // namespace ompl_dqn::maps
