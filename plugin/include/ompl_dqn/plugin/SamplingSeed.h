#pragma once
/// \file SamplingSeed.h
/// \brief Seeding OMPL's random number generation, so that the sampling planners repeat their runs.

#include <cstdint>

namespace ompl_dqn::plugin {

/// \brief The largest seed OMPL 1.5 tells apart: its seed generator (std::ranlux24_base) is seeded through a
/// linear congruential engine modulo 2147483563, so seeds that differ by a multiple of it give the same
/// numbers, and 0 is refused.
constexpr std::uint32_t kMaxSamplingSeed = 2147483562u;

/// \brief The OMPL seed of the project seed \p seed (a map set's --seed): \p seed itself in
/// [1, kMaxSamplingSeed], otherwise a mix of its 64 bits into that range.
std::uint32_t samplingSeedFor(std::uint64_t seed);

/// \brief Seeds OMPL's random number generation with \p seed in [1, kMaxSamplingSeed] (ompl::RNG::setSeed,
/// with OMPL's own messages about it silenced): every ompl::RNG made afterwards (a sampler, a planner's
/// generator) draws its seed from a sequence that starts again at \p seed, so the same planners made and run
/// in the same order repeat their samples. Returns true when OMPL's recorded seed (ompl::RNG::getSeed(), the
/// "N is the random seed" line of a benchmark log) is now \p seed; false when OMPL's random numbers were
/// already in use with another first seed, which OMPL then keeps reporting (generators made before this call
/// keep their state either way). Throws std::invalid_argument for a seed outside the range.
bool seedSampling(std::uint32_t seed);

}  // namespace ompl_dqn::plugin
