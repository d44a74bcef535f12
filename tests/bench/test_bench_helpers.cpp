#include <gtest/gtest.h>

#include <cstdint>

#include "bench_cli.h"
#include "bench_stats.h"

namespace {

bool count(const char* text, uint64_t min, uint64_t max, uint64_t* out) {
  return bench::parse_count("test", "--n", text, min, max, out);
}

TEST(BenchCount, AcceptsDecimalCountsInRange) {
  uint64_t v = 0;
  EXPECT_TRUE(count("1", 1, 10, &v));
  EXPECT_EQ(v, 1u);
  EXPECT_TRUE(count("10", 1, 10, &v));
  EXPECT_EQ(v, 10u);
  EXPECT_TRUE(count("0", 0, 10, &v));
  EXPECT_EQ(v, 0u);
  EXPECT_TRUE(count("18446744073709551615", 0, UINT64_MAX, &v));
  EXPECT_EQ(v, UINT64_MAX);
}

TEST(BenchCount, RefusesWhatAtoiWouldHaveReadAsSomeNumber) {
  uint64_t v = 7;
  for (const char* bad : {"", "abc", "-1", "+3", " 3", "3 ", "12x", "0x10", "1e3", "18446744073709551616"})
    EXPECT_FALSE(count(bad, 0, UINT64_MAX, &v)) << "'" << bad << "'";
  EXPECT_FALSE(count("0", 1, 10, &v));
  EXPECT_FALSE(count("11", 1, 10, &v));
  EXPECT_EQ(v, 7u) << "a refused value leaves the output alone";
}

TEST(BenchMedian, IsTheMiddleOrTheMeanOfTheMiddleTwo) {
  EXPECT_EQ(bench::median({}), 0.0);
  EXPECT_EQ(bench::median({5.0}), 5.0);
  EXPECT_EQ(bench::median({9.0, 1.0, 5.0}), 5.0);
  EXPECT_EQ(bench::median({4.0, 1.0, 3.0, 100.0}), 3.5);
}

}  // namespace
