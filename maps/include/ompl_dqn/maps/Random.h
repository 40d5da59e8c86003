#pragma once
/// \file Random.h
/// \brief The random engine of the whole project and the two draws built on it. Everything random takes an
/// explicit, seeded Rng, so the same seed gives the same result on every platform and standard library.

#include <cstdint>
#include <random>

namespace ompl_dqn::maps {

/// \brief The random engine of the whole project: explicit, seeded, the same sequence on every platform.
using Rng = std::mt19937_64;

/// \brief A uniform integer in [0, n) from \p rng (n > 0), exactly uniform and identical on every standard
/// library.
std::uint64_t uniformBelow(Rng& rng, std::uint64_t n);

/// \brief A uniform double in [0, 1) from the top 53 bits of one draw (identical on every standard library,
/// unlike std::uniform_real_distribution).
inline double uniform01(Rng& rng) { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); }

}  // namespace ompl_dqn::maps
