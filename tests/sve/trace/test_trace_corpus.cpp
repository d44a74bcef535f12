// The fuzz seed corpus is written by tests/fuzz/gen_trace_corpus.py, an
// encoder of docs/TRACE.md independent of TraceWriter: its valid_* traces
// must read without error (the specification is enough to write a trace),
// every other file must stop with an error that names an offset inside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "sve/trace_reader.h"

namespace sve {
namespace {

TEST(TraceCorpus, ValidTracesReadCleanlyAndDamagedOnesNameAnOffset) {
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(SVE_TRACE_CORPUS)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string name = entry.path().filename().string();
    const bool valid = name.starts_with("valid_");
    ++files;
    try {
      auto r = TraceReader::from_bytes(bytes, name);
      Call c;
      uint64_t calls = 0;
      while (r.next(c)) ++calls;
      if (valid) {
        EXPECT_FALSE(r.error()) << r.error()->what();
      } else {
        ASSERT_TRUE(r.error()) << name << " read without error (" << calls << " calls)";
        EXPECT_LT(r.error()->offset, bytes.size()) << r.error()->what();
      }
    } catch (const TraceError& e) {
      EXPECT_FALSE(valid) << e.what();
      EXPECT_LT(e.offset, bytes.size()) << e.what();
    }
  }
  EXPECT_GE(files, 15u);
}

}  // namespace
}  // namespace sve
