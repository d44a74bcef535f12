#include <gtest/gtest.h>

#include <cmath>

#include "sve/verify/bisect.h"

using namespace sve::verify;

TEST(Bisection, FindsTheFirstDifferingDrawOfAPersistentDifferenceInLogProbes) {
  for (uint64_t culprit = 100; culprit < 164; ++culprit) {
    int calls = 0;
    const Bisection b = bisect_draws(100, 163, [&](uint64_t n) { ++calls; return n >= culprit; });
    ASSERT_TRUE(b.draw.has_value());
    EXPECT_EQ(*b.draw, culprit);
    EXPECT_EQ(b.from_first, culprit == 100);
    EXPECT_LE(calls, 1 + 6);  // last, then log2(64)
    EXPECT_EQ(size_t(calls), b.probes.size());
  }
}

TEST(Bisection, NoDifferenceAfterTheLastDrawFindsNoDraw) {
  const Bisection b = bisect_draws(0, 9, [](uint64_t) { return false; });
  EXPECT_FALSE(b.draw.has_value());
  EXPECT_EQ(b.probes.size(), 1u);
}

TEST(Bisection, ADifferenceLaterPaintedOverStillYieldsADrawThatIntroducesOne) {
  // Draw 3 differs, draw 5 covers it, draw 8 differs again.
  auto differs = [](uint64_t n) { return (n >= 3 && n < 5) || n >= 8; };
  const Bisection b = bisect_draws(0, 9, differs);
  ASSERT_TRUE(b.draw.has_value());
  EXPECT_TRUE(differs(*b.draw));
  EXPECT_FALSE(differs(*b.draw - 1));
}

TEST(Bisection, OneDrawFrame) {
  const Bisection b = bisect_draws(7, 7, [](uint64_t) { return true; });
  EXPECT_EQ(b.draw, 7u);
  EXPECT_TRUE(b.from_first);
}
