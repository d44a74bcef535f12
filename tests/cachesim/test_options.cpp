// The two command lines: native cache specifications and Dinero IV's flags
// must describe the same cache the same way; bad options name themselves.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "options.h"

namespace cachesim::tool {
namespace {

Config dinero(std::vector<std::string> args) { return parse_dinero_command_line(args).caches.at(0).config; }
Config native(const std::string& spec) { return parse_cache_spec(spec).config; }

TEST(DineroFlags, ParseToTheSameConfigAsTheNativeSpecification) {
  EXPECT_EQ(dinero({"-l1-usize", "32k", "-l1-ubsize", "32", "-l1-uassoc", "4", "-l1-urepl", "l", "-l1-uwalloc", "a", "-l1-uwback",
                    "a", "-informat", "d"}),
            native("size=32k,line=32,assoc=4,repl=lru,alloc=always,write=back"));
  EXPECT_EQ(dinero({"-l1-usize", "8192", "-l1-ubsize", "16", "-l1-uassoc", "1", "-l1-urepl", "f", "-l1-uwalloc", "n", "-l1-uwback",
                    "n"}),
            native("l1:size=8k,line=16,assoc=1,repl=fifo,alloc=never,write=through"));
  EXPECT_EQ(dinero({"-l1-usize", "1m", "-l1-ubsize", "64", "-l1-uassoc", "16384", "-l1-urepl", "r", "-l1-uwalloc", "f"}),
            native("size=1M,line=64,assoc=16384,repl=random,seed=1,alloc=nofetch"));
  EXPECT_EQ(native("size=1M,line=64,assoc=full").ways(), 16384u);
  // Dinero's nofetch write-back always writes back once the access has
  // made the line valid (docs/CACHESIM.md), so f means write-back.
  EXPECT_EQ(dinero({"-l1-usize", "4k", "-l1-ubsize", "32", "-l1-uwback", "f"}), native("size=4k,line=32,write=back"));
}

TEST(DineroFlags, DefaultsAreDinerosAndTheCountersAreKept) {
  const RunOptions o = parse_dinero_command_line(std::vector<std::string>{
      "-l1-usize", "16k", "-l1-ubsize", "32", "-maxcount", "100", "-skipcount", "5", "-flushcount", "7", "-stat-idcombine"});
  EXPECT_TRUE(o.dinero);
  EXPECT_EQ(o.format, TraceFormat::dinero_ext);  // Dinero IV reads extended din unless told otherwise
  EXPECT_EQ(o.maxcount, 100u);
  EXPECT_EQ(o.skipcount, 5u);
  EXPECT_EQ(o.flushcount, 7u);
  EXPECT_EQ(o.caches.at(0).config, native("size=16k,line=32,assoc=1,repl=lru,alloc=always,write=back"));
  ASSERT_EQ(o.inputs.size(), 1u);
  EXPECT_EQ(o.inputs[0].path, "-");
  EXPECT_TRUE(is_dinero_command_line(std::vector<std::string>{"-l1-usize", "16k"}));
  EXPECT_FALSE(is_dinero_command_line(std::vector<std::string>{"run", "--cache", "size=1k"}));
}

std::string dinero_error(std::vector<std::string> args) {
  try {
    parse_dinero_command_line(args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

TEST(DineroFlags, UnsupportedFlagsAreRefusedByName) {
  EXPECT_EQ(dinero_error({"-l1-usize", "8k", "-l1-ubsize", "16", "-l1-ufetch", "a"}),
            "-l1-ufetch a: only demand fetch (d) is supported");
  EXPECT_EQ(dinero_error({"-l2-usize", "8k"}),
            "Dinero flag '-l2-usize' is not supported: cachesim's Dinero mode simulates one level-1 unified cache (-l1-u*)");
  EXPECT_EQ(dinero_error({"-l1-usize"}), "Dinero flag '-l1-usize' needs an argument (P)");
  EXPECT_EQ(dinero_error({"-l1-ubsize", "16"}), "a Dinero command line needs -l1-usize and -l1-ubsize");
  EXPECT_EQ(dinero_error({"-l1-usize", "8k", "-l1-ubsize", "16", "-l1-uassoc", "3"}),
            "l1-ucache: associativity 3 does not divide 512 lines into a power-of-two number of sets");
  EXPECT_EQ(dinero_error({"-l1-usize", "8q"}), "-l1-usize '8q' is not an unsigned number");
}

TEST(CacheSpec, ParsesEveryKey) {
  const CacheSpec s = parse_cache_spec("texture:size=8k,line=32,assoc=2,repl=random,seed=9,write=through,alloc=never,"
                                       "range=1000-1fff,range=0x4000-0x4fff,stream=3");
  EXPECT_EQ(s.name, "texture");
  EXPECT_EQ(s.config.size, 8192u);
  EXPECT_EQ(s.config.ways(), 2u);
  EXPECT_EQ(s.config.seed, 9u);
  EXPECT_FALSE(s.config.write_back);
  EXPECT_EQ(s.config.write_allocate, WriteAllocate::never);
  ASSERT_EQ(s.ranges.size(), 2u);
  EXPECT_EQ(s.ranges[0], (AddressRange{0x1000, 0x2000}));  // HI is inclusive
  EXPECT_EQ(s.stream, 3u);
  EXPECT_FALSE(parse_cache_spec("size=1k,line=32,off").config.enabled);
}

TEST(CacheSpec, BadKeysAndValuesNameTheCacheAndKey) {
  const auto error = [](const char* spec) {
    try {
      parse_cache_spec(spec);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("c:size=1k,colour=red"),
            "cache 'c': unknown key 'colour' (size, line, assoc, repl, seed, write, alloc, range, stream, off)");
  EXPECT_EQ(error("c:repl=plru"), "cache 'c': repl 'plru' is not one of l (LRU), f (FIFO), r (random)");
  EXPECT_EQ(error("c:size"), "cache 'c': size needs a value (size=...)");
  EXPECT_EQ(error("c:line=48"), "cache 'c': line size 48 is not a power of two >= 2");
  EXPECT_EQ(error("c:range=20-10"), "range '20-10' ends before it starts");
}

TEST(Inputs, NameEqualsPathBindsOnlyKnownCaches) {
  const std::vector<CacheSpec> caches = {parse_cache_spec("texture:size=1k"), parse_cache_spec("color:size=1k")};
  EXPECT_EQ(parse_input("texture=a.din", caches), (Input{"a.din", "texture"}));
  EXPECT_EQ(parse_input("odd=name.din", caches), (Input{"odd=name.din", ""}));
  EXPECT_EQ(parse_input("-", caches), (Input{"-", ""}));
}

}  // namespace
}  // namespace cachesim::tool
