#include <gtest/gtest.h>

#include <algorithm>

#include "sve/verify/counters.h"

using namespace sve::verify;

namespace {

const CounterCheck& check(const CounterComparison& c, const std::string& name) {
  const auto it = std::find_if(c.checks.begin(), c.checks.end(), [&](const CounterCheck& k) { return k.name == name; });
  EXPECT_NE(it, c.checks.end()) << name;
  return *it;
}

Counters reference() {
  return {{"triangles_in", 1000}, {"triangles_culled", 10}, {"triangles_drawn", 990}, {"fragments", 50000},
          {"fragments_passed", 40000}, {"texels", 200000}, {"edge_fragments", 300}, {"clip_vertices", 0}};
}

}  // namespace

TEST(CounterComparison, IdenticalCountsPass) {
  Counters test = reference();
  test.erase("edge_fragments");
  test.erase("clip_vertices");
  const CounterComparison c = compare_counters(test, reference());
  EXPECT_TRUE(c.ok());
  EXPECT_EQ(c.checks.size(), 6u);
  EXPECT_TRUE(c.missing.empty());
}

TEST(CounterComparison, TrianglesInMustMatchExactlyWhenNothingWasClipped) {
  Counters test = reference();
  test["triangles_in"] = 1001;
  const CounterComparison c = compare_counters(test, reference());
  EXPECT_FALSE(c.ok());
  EXPECT_FALSE(check(c, "triangles_in").ok);
  EXPECT_EQ(check(c, "triangles_in").allowed, 0u);
}

TEST(CounterComparison, FragmentsMayDifferByTheEdgeFragmentsAndNoMore) {
  Counters test = reference();
  test["fragments"] = 50300;
  test["fragments_passed"] = 39700;
  test["texels"] = 200000 + 8 * 300;
  EXPECT_TRUE(compare_counters(test, reference()).ok());
  test["fragments"] = 50301;
  const CounterComparison c = compare_counters(test, reference());
  EXPECT_FALSE(check(c, "fragments").ok);
  EXPECT_TRUE(check(c, "fragments_passed").ok);
  EXPECT_NE(check(c, "fragments").rule.find("edge_fragments"), std::string::npos);
}

TEST(CounterComparison, WithoutEdgeFragmentsTheBoundIsTwoPercentAndTheRuleSaysSo) {
  Counters ref = reference();
  ref.erase("edge_fragments");
  Counters test = ref;
  test["fragments"] = 51000;  // 2% of 50000
  CounterComparison c = compare_counters(test, ref);
  EXPECT_TRUE(check(c, "fragments").ok);
  EXPECT_EQ(check(c, "fragments").allowed, 1000u);
  EXPECT_NE(check(c, "fragments").rule.find("2%"), std::string::npos);
  test["fragments"] = 51001;
  EXPECT_FALSE(compare_counters(test, ref).ok());
}

TEST(CounterComparison, ClipVerticesBoundTheTriangleCounts) {
  Counters ref = reference();
  ref["clip_vertices"] = 14;
  Counters test = ref;
  test["triangles_in"] = 1000 - 14;
  EXPECT_TRUE(compare_counters(test, ref).ok());
  test["triangles_in"] = 1000 - 15;
  EXPECT_FALSE(compare_counters(test, ref).ok());
}

TEST(CounterComparison, TrianglesDrawnAndCulledAreReportedNotJudged) {
  Counters test = reference();
  test["triangles_drawn"] = 1;
  test["triangles_culled"] = 999;
  const CounterComparison c = compare_counters(test, reference());
  EXPECT_TRUE(c.ok());
  for (const char* name : {"triangles_drawn", "triangles_culled"}) {
    EXPECT_FALSE(check(c, name).judged);
    EXPECT_NE(check(c, name).rule.find("not judged"), std::string::npos);
  }
}

TEST(CounterComparison, CountersOneSideLacksAreListedNotCompared) {
  Counters test = reference();
  test.erase("texels");
  const CounterComparison c = compare_counters(test, {{"triangles_in", 1000}});
  EXPECT_EQ(c.checks.size(), 1u);
  EXPECT_NE(std::find(c.missing.begin(), c.missing.end(), "texels (emdavid)"), c.missing.end());
  EXPECT_NE(std::find(c.missing.begin(), c.missing.end(), "fragments (simdavid)"), c.missing.end());
}
