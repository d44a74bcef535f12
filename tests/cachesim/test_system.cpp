// Several caches in one pass: the routing rules of system.h (bound input,
// stream tag, address range, default), the end-of-trace copy-back, the
// Dinero counters of a run, and the report layouts.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "options.h"
#include "report.h"
#include "run.h"

namespace cachesim::tool {
namespace {

CacheSpec spec(const std::string& s) { return parse_cache_spec(s); }

TEST(Routing, TagThenRangeThenDefaultAndUnroutedIsCounted) {
  System sys({spec("texture:size=1k,line=32,stream=1"), spec("color:size=1k,line=32,range=1000-1fff"),
              spec("depth:size=1k,line=32,range=2000-2fff")});
  sys.feed({0x1000, 4, RefKind::read, 1});   // tag 1 wins over the colour range
  sys.feed({0x1004, 4, RefKind::write, 0});  // colour range
  sys.feed({0x2000, 4, RefKind::read, 0});   // depth range
  sys.feed({0x9000, 4, RefKind::read, 0});   // nobody: no default cache
  sys.feed({0x9000, 4, RefKind::read, 7});   // unclaimed tag, no range: nobody either
  EXPECT_EQ(sys.stats(0).total_fetches(), 1u);
  EXPECT_EQ(sys.stats(1).total_fetches(), 1u);
  EXPECT_EQ(sys.stats(2).total_fetches(), 1u);
  EXPECT_EQ(sys.records(), 5u);
  EXPECT_EQ(sys.unrouted(), 2u);
}

TEST(Routing, CachesWithoutRulesAllSeeTheRestSideBySide) {
  System sys({spec("lru:size=64,line=16,assoc=full"), spec("fifo:size=64,line=16,assoc=full,repl=fifo")});
  for (const uint64_t line : {0, 1, 2, 3, 0, 4, 0}) sys.feed({line * 16, 4, RefKind::read, 0});
  EXPECT_EQ(sys.stats(0).total_misses(), 5u);  // LRU keeps L0 (touched before L4)
  EXPECT_EQ(sys.stats(1).total_misses(), 6u);  // FIFO evicts L0, the first filled, for L4
  sys.feed({0, 0, RefKind::invalidate, 0});    // whole-cache records go to every cache
  sys.feed({0, 4, RefKind::read, 0});
  EXPECT_EQ(sys.stats(0).total_misses(), 6u);
  EXPECT_EQ(sys.stats(1).total_misses(), 7u);
}

TEST(Routing, FinishCopiesBackWhatIsStillDirtyAsDineroDoes) {
  System sys({spec("c:size=64,line=16")});
  sys.feed({0x00, 4, RefKind::write, 0});
  sys.feed({0x10, 4, RefKind::write, 0});
  EXPECT_EQ(sys.stats(0).bytes_written, 0u);
  sys.finish();
  EXPECT_EQ(sys.stats(0).bytes_written, 32u);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "cachesim_" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(Run, BoundInputsFeedOnlyTheirCacheAndTheCountersApplyAcrossInputs) {
  RunOptions o;
  o.caches = {spec("texture:size=1k,line=32"), spec("color:size=1k,line=32")};
  const std::string tex = write_temp("tex.din", "0 100 4\n0 104 4\n0 200 4\n");
  const std::string col = write_temp("col.din", "1 100 4\n1 104 4\n");
  o.inputs = {{tex, "texture"}, {col, "color"}};
  System all = run(o, nullptr);
  EXPECT_EQ(all.stats(0).total_fetches(), 3u);
  EXPECT_EQ(all.stats(1).total_fetches(), 2u);
  EXPECT_EQ(all.stats(1).bytes_written, 32u);  // the dirty colour line, copied back at the end
  o.skipcount = 1;
  o.maxcount = 3;  // records 2..4 of the concatenated inputs
  System part = run(o, nullptr);
  EXPECT_EQ(part.stats(0).total_fetches(), 2u);
  EXPECT_EQ(part.stats(1).total_fetches(), 1u);
  o.inputs = {{tex, "nosuch"}};
  EXPECT_THROW(run(o, nullptr), std::invalid_argument);
  std::remove(tex.c_str());
  std::remove(col.c_str());
}

TEST(Report, DineroLayoutCarriesTheCountsInDinerosColumns) {
  System sys({spec("l1-ucache:size=8k,line=16,assoc=4")});
  for (const uint64_t a : {0x1000, 0x1004, 0x2000}) sys.feed({a, 4, RefKind::read, 0});
  sys.feed({0x1010, 4, RefKind::write, 0});
  sys.feed({0x3000, 4, RefKind::ifetch, 0});
  sys.finish();
  std::ostringstream out;
  print_cache_table(out, "l1-ucache", sys.stats(0));
  const std::string t = out.str();
  EXPECT_NE(t.find(" Demand Fetches\t\t           5\t           1\t           4\t           3\t           1\t           0\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(" Demand Misses\t\t           4\t           1\t           3\t           2\t           1\t           0\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find("  Demand miss rate\t      0.8000\t      1.0000\t      0.7500\t      0.6667\t      1.0000\t      0.0000\n"),
            std::string::npos)
      << t;
  EXPECT_NE(t.find(" Bytes From Memory\t          64\n"), std::string::npos) << t;
  EXPECT_NE(t.find(" Bytes To Memory\t          16\n ( / Demand Writes)\t     16.0000\n"), std::string::npos) << t;
}

TEST(Report, JsonHasOneEntryPerCacheWithIntegerCounts) {
  RunOptions o;
  o.caches = {spec("a:size=1k,line=32"), spec("b:size=2k,line=64,assoc=full")};
  System sys(o.caches);
  sys.feed({0x40, 4, RefKind::read, 0});
  const std::string j = json_report(sys, o);
  EXPECT_NE(j.find("\"name\": \"b\""), std::string::npos);
  EXPECT_NE(j.find("\"total\": 1,"), std::string::npos) << j;
  EXPECT_NE(j.find("\"description\": \"2 KiB, 64 B lines, fully associative, LRU, write-back, write-allocate\""), std::string::npos) << j;
}

}  // namespace
}  // namespace cachesim::tool
