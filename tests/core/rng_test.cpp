#include "core/rng.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace ivrl {
namespace {

TEST(Rng, Mix64MatchesSplitMix64ReferenceOutput) {
  // SplitMix64 started at state 0 first outputs 0xe220a8397b1dcdaf (Vigna's splitmix64.c).
  EXPECT_EQ(mix64(0), 0xe220a8397b1dcdafULL);
}

TEST(Rng, Xoshiro256StarStarMatchesReferenceVector) {
  // Reference xoshiro256** from state {1, 2, 3, 4}.
  Rng rng;
  rng.set_state({1, 2, 3, 4});
  EXPECT_EQ(rng.next_u64(), 11520ULL);
  EXPECT_EQ(rng.next_u64(), 0ULL);
  EXPECT_EQ(rng.next_u64(), 1509978240ULL);
  EXPECT_EQ(rng.next_u64(), 1215971899390074240ULL);
}

TEST(Rng, SeedingIsGolden) {
  Rng rng(42);
  EXPECT_EQ(rng.next_u64(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(rng.next_u64(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(rng.next_u64(), 0xae17533239e499a1ULL);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferentStream) {
  Rng a(7);
  Rng b(7);
  Rng c(8);
  int differing = 0;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.next_u64();
    ASSERT_EQ(x, b.next_u64());
    differing += x != c.next_u64() ? 1 : 0;
  }
  EXPECT_EQ(differing, 1000);
}

TEST(Rng, DeriveSeedGivesDistinctStableStreams) {
  EXPECT_EQ(derive_seed(7, std::uint64_t{0}), 0xf8f608b89468d0fcULL);
  EXPECT_EQ(derive_seed(7, std::uint64_t{1}), 0x64b22ccecb9f6f45ULL);
  EXPECT_EQ(derive_seed(7, "envs"), 0x85c565349de909f7ULL);
  EXPECT_NE(derive_seed(7, "envs"), derive_seed(7, "agent"));
  EXPECT_NE(derive_seed(7, std::uint64_t{3}), derive_seed(8, std::uint64_t{3}));
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t i = 0; i < 10000; ++i) seeds.push_back(derive_seed(0, i));
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::adjacent_find(seeds.begin(), seeds.end()), seeds.end());
}

TEST(Rng, SavedStateReplaysTheStream) {
  Rng rng(5);
  rng.next_u64();
  const Rng::State saved = rng.state();
  std::vector<std::uint64_t> first;
  for (int i = 0; i < 10; ++i) first.push_back(rng.next_u64());
  rng.set_state(saved);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(rng.next_u64(), first[static_cast<std::size_t>(i)]);
}

TEST(Rng, UniformStaysInRangeWithTheRightMean) {
  Rng rng(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    const float f = rng.uniform_float();
    ASSERT_GE(f, 0.F);
    ASSERT_LT(f, 1.F);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Rng, BelowIsUnbiasedByChiSquare) {
  Rng rng(3);
  constexpr int kBins = 7;
  constexpr int kDraws = 70000;
  std::vector<int> counts(kBins, 0);
  for (int i = 0; i < kDraws; ++i) {
    const std::uint32_t x = rng.below(kBins);
    ASSERT_LT(x, static_cast<std::uint32_t>(kBins));
    ++counts[x];
  }
  double chi2 = 0;
  for (int count : counts) chi2 += std::pow(count - kDraws / kBins, 2) / (kDraws / kBins);
  EXPECT_LT(chi2, 22.46);  // p = 0.001 critical value for 6 degrees of freedom
}

TEST(Rng, UniformIntIsInclusive) {
  Rng rng(9);
  bool seen_lo = false;
  bool seen_hi = false;
  for (int i = 0; i < 1000; ++i) {
    const int x = rng.uniform_int(-2, 2);
    ASSERT_GE(x, -2);
    ASSERT_LE(x, 2);
    seen_lo |= x == -2;
    seen_hi |= x == 2;
  }
  EXPECT_TRUE(seen_lo && seen_hi);
}

TEST(Rng, NormalHasUnitMoments) {
  Rng rng(11);
  double sum = 0;
  double sum_sq = 0;
  constexpr int kDraws = 200000;
  for (int i = 0; i < kDraws; ++i) {
    const double x = rng.normal();
    sum += x;
    sum_sq += x * x;
  }
  EXPECT_NEAR(sum / kDraws, 0.0, 0.01);
  EXPECT_NEAR(sum_sq / kDraws, 1.0, 0.02);
}

}  // namespace
}  // namespace ivrl
