#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <stdexcept>

#include "ompl_dqn/plugin/SamplingSeed.h"

using namespace ompl_dqn;

TEST(SamplingSeed, SeedsInOmplsRangeAreKeptAndOthersMixedIntoIt) {
  EXPECT_EQ(plugin::samplingSeedFor(1), 1u);
  EXPECT_EQ(plugin::samplingSeedFor(101), 101u);
  EXPECT_EQ(plugin::samplingSeedFor(2147483562), 2147483562u);
  // SplitMix64's finaliser of seed + 0x9E3779B97F4A7C15, modulo 2147483562, plus 1 (computed in Python).
  EXPECT_EQ(plugin::samplingSeedFor(0), 1762605596u);
  EXPECT_EQ(plugin::samplingSeedFor(2147483563), 1232574735u);
  EXPECT_EQ(plugin::samplingSeedFor(4294967296ULL), 1900995425u);
  EXPECT_EQ(plugin::samplingSeedFor(18446744073709551615ULL), 1568526135u);
  EXPECT_THROW(plugin::seedSampling(0), std::invalid_argument);
  EXPECT_THROW(plugin::seedSampling(plugin::kMaxSamplingSeed + 1), std::invalid_argument);
}

TEST(SamplingSeed, ReseedingRestartsTheGeneratorsMadeAfterwards) {
  plugin::seedSampling(17);
  ompl::RNG a;
  const double x = a.uniform01(), y = a.uniform01();
  plugin::seedSampling(17);  // after a generator was made: OMPL says "too late", yet restarts the sequence
  ompl::RNG b;
  EXPECT_EQ(b.uniform01(), x);
  EXPECT_EQ(b.uniform01(), y);
  plugin::seedSampling(18);
  ompl::RNG c;
  EXPECT_NE(c.uniform01(), x);
}

TEST(SamplingSeed, ASeedAfterTheFirstGeneratorIsNotWhatOmplRecords) {
  // ctest runs every test in a process of its own; run together, an earlier test made the first generator.
  if (!plugin::seedSampling(23)) GTEST_SKIP() << "OMPL's generators were used earlier in this process";
  EXPECT_EQ(ompl::RNG::getSeed(), 23u);
  ompl::RNG used;
  EXPECT_FALSE(plugin::seedSampling(29));  // the log's seed line would still say 23
  EXPECT_EQ(ompl::RNG::getSeed(), 23u);
  EXPECT_TRUE(plugin::seedSampling(23));
}
