#include "algo/track/swarm_optimizer.hpp"

#include <gtest/gtest.h>

namespace stridecam {
namespace {

SwarmProblem box(int dims, float lo, float hi) {
  SwarmProblem p;
  p.dims = dims;
  for (int d = 0; d < dims; ++d) {
    p.lower[d] = lo;
    p.upper[d] = hi;
  }
  return p;
}

TEST(SwarmOptimizer, FindsTheMinimumOfAShiftedBowl) {
  SwarmOptimizer swarm;
  Xorshift64 rng(3);
  const float target[4] = {1.5F, -2.0F, 0.25F, 3.0F};
  int calls = 0;
  const SwarmResult r = swarm.minimize(box(4, -5, 5), 20, 40, rng, [&](const float* x) {
    ++calls;
    float c = 0;
    for (int d = 0; d < 4; ++d)
      c += (x[d] - target[d]) * (x[d] - target[d]);
    return c;
  });
  EXPECT_EQ(calls, 20 * 41);  // the budget is exactly particles x (iterations + 1)
  for (int d = 0; d < 4; ++d)
    EXPECT_NEAR(r.best[d], target[d], 0.05F);
  EXPECT_LT(r.best_cost, 0.005F);
}

TEST(SwarmOptimizer, StaysInsideTheBoundsAndUsesSeeds) {
  SwarmOptimizer swarm;
  Xorshift64 rng(5);
  SwarmProblem p = box(2, 0, 1);
  p.seed_count = 1;
  p.seeds[0] = {0.7F, 0.7F};
  bool inside = true;
  bool first_is_seed = false;
  int calls = 0;
  swarm.minimize(p, 8, 10, rng, [&](const float* x) {
    if (calls++ == 0) first_is_seed = x[0] == 0.7F && x[1] == 0.7F;
    inside = inside && x[0] >= 0 && x[0] <= 1 && x[1] >= 0 && x[1] <= 1;
    return -x[0] - x[1];  // pushes against the upper bounds
  });
  EXPECT_TRUE(inside);
  EXPECT_TRUE(first_is_seed);
}

TEST(SwarmOptimizer, SameSeedSameResult) {
  auto run = [](std::uint64_t seed) {
    SwarmOptimizer swarm;
    Xorshift64 rng(seed);
    return swarm.minimize(box(3, -1, 1), 10, 5, rng, [](const float* x) {
      return (x[0] - 0.3F) * (x[0] - 0.3F) + x[1] * x[1] * x[2] * x[2] + x[2];
    });
  };
  const SwarmResult a = run(11);
  const SwarmResult b = run(11);
  const SwarmResult c = run(12);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.best_cost, b.best_cost);
  EXPECT_NE(a.best, c.best);
}

// The tracker rewinds the sequence after a search it discards.
TEST(Xorshift64, ReseedingWithItsStateResumesTheSequence) {
  Xorshift64 rng(11);
  rng.next();
  const std::uint64_t saved = rng.state();
  const std::uint64_t a = rng.next();
  const std::uint64_t b = rng.next();
  rng.reseed(saved);
  EXPECT_EQ(rng.next(), a);
  EXPECT_EQ(rng.next(), b);
  EXPECT_NE(a, b);
}

TEST(Xorshift64, UniformIsInTheUnitInterval) {
  Xorshift64 rng(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const float u = rng.uniform();
    ASSERT_GE(u, 0.0F);
    ASSERT_LT(u, 1.0F);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.01);
}

}  // namespace
}  // namespace stridecam
