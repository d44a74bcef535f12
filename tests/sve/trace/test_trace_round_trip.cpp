// Writing calls and reading them back gives the same calls: every argument
// kind, memory before and after a call, surfaces, frames, threads, for
// chunk sizes from "one call per chunk" to the default.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>

#include "sve/dispatch_table.h"
#include "sve/trace_reader.h"
#include "sve/trace_writer.h"
#include "trace_samples.h"

namespace sve {
namespace {

TEST(TraceRoundTrip, SampleCallsUseEveryArgumentKind) {
  std::set<ArgKind> kinds;
  for (const Call& c : test::every_kind_calls()) {
    for (const Arg& a : c.args) kinds.insert(a.kind);
    kinds.insert(c.ret.kind);
  }
  for (int k = 0; k <= static_cast<int>(ArgKind::FunctionPointer); ++k) {
    EXPECT_TRUE(kinds.count(static_cast<ArgKind>(k))) << "no sample call has a " << kind_name(static_cast<ArgKind>(k));
  }
}

class TraceRoundTripChunks : public ::testing::TestWithParam<uint32_t> {};

TEST_P(TraceRoundTripChunks, EveryCallReadsBackEqual) {
  const auto calls = test::every_kind_calls();
  const auto result = test::read_all(test::trace_bytes(calls, WriterOptions{GetParam()}));
  ASSERT_FALSE(result.error) << result.error->what();
  ASSERT_EQ(result.calls.size(), calls.size());
  for (std::size_t i = 0; i < calls.size(); ++i) {
    EXPECT_EQ(result.calls[i], calls[i]) << "call #" << i << " " << call_info(calls[i].id).name;
  }
}

INSTANTIATE_TEST_SUITE_P(ChunkSizes, TraceRoundTripChunks, ::testing::Values(1u, 64u, 4096u, format::kDefaultChunkBytes));

TEST(TraceRoundTrip, MemoryRefsArriveAsTheCallsMemoryAndOutputs) {
  const auto path = std::filesystem::temp_directory_path() / "sve_trace_memory_refs.svet";
  const std::vector<uint8_t> vertices(100, 7), pixels = {1, 2, 3, 4};
  {
    TraceWriter w(path, "test");
    Call draw = make_call(CallId::glDrawArrays, GLenum{GL_TRIANGLES}, GLint{0}, GLsizei{3});
    const MemoryRef in[] = {{0x1000, vertices}};
    w.write(draw, in);
    Call read = make_call(CallId::glReadPixels, GLint{0}, GLint{0}, GLsizei{1}, GLsizei{1}, GLenum{GL_RGBA},
                          GLenum{GL_UNSIGNED_BYTE}, reinterpret_cast<void*>(0x2000));
    const MemoryRef out[] = {{0x2000, pixels}};
    w.write(read, {}, out);
    EXPECT_EQ(w.calls_written(), 2u);
    EXPECT_EQ(w.counts()[static_cast<std::size_t>(CallId::glDrawArrays)], 1u);
    EXPECT_EQ(w.counts()[static_cast<std::size_t>(CallId::glFlush)], 0u);
  }  // the destructor closes
  TraceReader r(path);
  Call c;
  ASSERT_TRUE(r.next(c));
  ASSERT_EQ(c.memory.size(), 1u);
  EXPECT_EQ(c.memory[0], (MemoryBlock{0x1000, vertices}));
  ASSERT_NE(c.find_memory(0x1000 + 96, 4), nullptr);
  EXPECT_EQ(c.find_memory(0x1000 + 97, 4), nullptr);
  ASSERT_TRUE(r.next(c));
  EXPECT_EQ(c.index, 1u);
  ASSERT_EQ(c.outputs.size(), 1u);
  EXPECT_EQ(c.outputs[0], (MemoryBlock{0x2000, pixels}));
  EXPECT_FALSE(r.next(c));
  EXPECT_FALSE(r.error());
  EXPECT_EQ(r.header().producer, "test");
  EXPECT_EQ(r.header().pointer_size, sizeof(void*));
  std::filesystem::remove(path);
}

TEST(TraceRoundTrip, StatsChunkCountsEachFunction) {
  auto calls = test::every_kind_calls();
  calls.push_back(calls.back());  // a second eglSwapBuffers
  const std::string bytes = test::trace_bytes(calls);
  auto r = TraceReader::from_bytes(bytes);
  Call c;
  std::map<CallId, uint64_t> counted;
  while (r.next(c)) ++counted[c.id];
  ASSERT_TRUE(r.stats());
  std::map<CallId, uint64_t> stored;
  for (const CallCount& s : *r.stats()) stored[s.id] = s.count;
  EXPECT_EQ(stored, counted);
  EXPECT_EQ(stored[CallId::eglSwapBuffers], 2u);
}

TEST(TraceRoundTrip, WriteAfterCloseThrows) {
  const auto path = std::filesystem::temp_directory_path() / "sve_trace_closed.svet";
  TraceWriter w(path, "test");
  w.close();
  EXPECT_THROW(w.write(make_call(CallId::glFlush)), std::logic_error);
  std::filesystem::remove(path);
}

TEST(TraceRoundTrip, UnwritablePathThrowsWithThePath) {
  try {
    TraceWriter w("/nonexistent-dir/x.svet", "test");
    FAIL() << "no exception";
  } catch (const std::system_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.svet"), std::string::npos) << e.what();
  }
}

TEST(TraceRoundTrip, ProducerTooLongForTheHeaderIsRefusedNotCut) {
  const auto path = std::filesystem::temp_directory_path() / "sve_trace_long_producer.svet";
  std::filesystem::remove(path);
  try {
    TraceWriter w(path, std::string(65536, 'p'));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("65536 bytes"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path)) << "nothing is created for a refused header";
  TraceWriter w(path, std::string(65535, 'p'));  // the largest that fits
  w.close();
  std::filesystem::remove(path);
}

TEST(TraceRoundTrip, FullDiskIsAnErrorNotASilentlyShortTrace) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  EXPECT_THROW(TraceWriter("/dev/full", "test"), std::system_error);
}

}  // namespace
}  // namespace sve
