#include "engine/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vector>

namespace msh::engine {
namespace {

// Golden values computed with an independent Python implementation of SplitMix64 seeding and
// xoshiro256** 1.0 (Blackman & Vigna, https://prng.di.unimi.it/xoshiro256starstar.c). SplitMix64
// with seed 0 starts 0xe220a8397b1dcdaf, as published.
TEST(Rng, GoldenValuesSeed0) {
  Rng rng(0);
  const std::uint64_t expected[] = {0x99ec5f36cb75f2b4ULL, 0xbf6e1f784956452aULL,
                                    0x1a5f849d4933e6e0ULL, 0x6aa594f1262d2d2cULL,
                                    0xbba5ad4a1f842e59ULL};
  for (std::uint64_t e : expected)
    EXPECT_EQ(rng.next_u64(), e);
}

TEST(Rng, GoldenValuesSeed42) {
  Rng rng(42);
  const std::uint64_t expected[] = {0x15780b2e0c2ec716ULL, 0x6104d9866d113a7eULL,
                                    0xae17533239e499a1ULL, 0xecb8ad4703b360a1ULL,
                                    0xfde6dc7fe2ec5e64ULL};
  for (std::uint64_t e : expected)
    EXPECT_EQ(rng.next_u64(), e);
}

TEST(Rng, SplitMixFirstOutputMatchesPublishedValue) {
  EXPECT_EQ(splitmix64_mix(0x9e3779b97f4a7c15ULL), 0xe220a8397b1dcdafULL);
}

TEST(Rng, GoldenUniform) {
  Rng rng(7);
  EXPECT_DOUBLE_EQ(rng.uniform(), 0.7005764821796896);
  EXPECT_DOUBLE_EQ(rng.uniform(), 0.2787512294737843);
  EXPECT_DOUBLE_EQ(rng.uniform(), 0.8396274618764198);
}

TEST(Rng, DeriveSeedGolden) {
  EXPECT_EQ(derive_seed(1, 2, 3), 0xf436f31aac2eab99ULL);
  EXPECT_EQ(derive_seed(0, 0, 0), 0x7322815082cd7547ULL);
}

TEST(Rng, DeriveSeedNoCollisionsOverAMillionIndicesAndStreams) {
  std::vector<std::uint64_t> seeds;
  seeds.reserve(3000000);
  for (std::uint64_t i = 0; i < 1000000; ++i) {
    for (std::uint64_t s = 1; s <= 3; ++s)
      seeds.push_back(derive_seed(12345, i, s));
  }
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::adjacent_find(seeds.begin(), seeds.end()), seeds.end());
  // Swapping trial index and stream id must not give the same seed.
  EXPECT_NE(derive_seed(9, 1, 2), derive_seed(9, 2, 1));
}

struct Moments {
  double mean = 0.0;
  double var = 0.0;
};
template <typename F>
Moments moments(F draw, int n) {
  double sum = 0.0;
  double sum2 = 0.0;
  for (int i = 0; i < n; ++i) {
    const double x = draw();
    sum += x;
    sum2 += x * x;
  }
  const double mean = sum / n;
  return {mean, sum2 / n - mean * mean};
}

constexpr int kDraws = 1000000;

TEST(Rng, UniformMoments) {
  Rng rng(1);
  const Moments m = moments([&] { return rng.uniform(); }, kDraws);
  EXPECT_NEAR(m.mean, 0.5, 0.002);
  EXPECT_NEAR(m.var, 1.0 / 12.0, 0.001);
  Rng r2(2);
  for (int i = 0; i < 1000; ++i) {
    const double x = r2.uniform(-3.0, 5.0);
    ASSERT_GE(x, -3.0);
    ASSERT_LT(x, 5.0);
  }
}

TEST(Rng, NormalMoments) {
  Rng rng(3);
  const Moments m = moments([&] { return rng.normal(2.0, 3.0); }, kDraws);
  EXPECT_NEAR(m.mean, 2.0, 0.01);
  EXPECT_NEAR(m.var, 9.0, 0.05);
}

TEST(Rng, ExponentialMoments) {
  Rng rng(4);
  const Moments m = moments([&] { return rng.exponential(0.5); }, kDraws);
  EXPECT_NEAR(m.mean, 2.0, 0.01);
  EXPECT_NEAR(m.var, 4.0, 0.06);
  EXPECT_THROW(rng.exponential(0.0), std::invalid_argument);
}

TEST(Rng, BernoulliRate) {
  Rng rng(5);
  int hits = 0;
  for (int i = 0; i < kDraws; ++i)
    hits += rng.bernoulli(0.3) ? 1 : 0;
  EXPECT_NEAR(hits / static_cast<double>(kDraws), 0.3, 0.002);
}

TEST(Rng, UniformIntIsUnbiasedAndInRange) {
  Rng rng(6);
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 700000; ++i) {
    const auto v = rng.uniform_int(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    ++counts[static_cast<std::size_t>(v + 3)];
  }
  for (int c : counts)
    EXPECT_NEAR(c, 100000, 1500);
  EXPECT_THROW(rng.uniform_index(0), std::invalid_argument);
  EXPECT_THROW(rng.uniform_int(2, 1), std::invalid_argument);
}

TEST(Rng, ChooseWeighted) {
  Rng rng(8);
  const double w[] = {1.0, 0.0, 3.0};
  std::vector<int> counts(3, 0);
  for (int i = 0; i < 400000; ++i)
    ++counts[rng.choose_weighted(w)];
  EXPECT_EQ(counts[1], 0);
  EXPECT_NEAR(counts[0] / 400000.0, 0.25, 0.004);
  EXPECT_NEAR(counts[2] / 400000.0, 0.75, 0.004);
  const double zero[] = {0.0, 0.0};
  EXPECT_THROW(rng.choose_weighted(zero), std::invalid_argument);
  const double negative[] = {1.0, -1.0};
  EXPECT_THROW(rng.choose_weighted(negative), std::invalid_argument);
}

TEST(Rng, SameSeedSameStreamDifferentSeedDifferent) {
  Rng a(99);
  Rng b(99);
  Rng c(100);
  int same_c = 0;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    same_c += (x == c.next_u64()) ? 1 : 0;
  }
  EXPECT_EQ(same_c, 0);
}

}  // namespace
}  // namespace msh::engine
