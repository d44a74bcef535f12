// Damaged traces: a trace cut at every chunk boundary reads cleanly up to
// there; cut inside a chunk, bit-flipped anywhere, or replaced by random
// bytes, the reader stops with an error naming the byte offset of the bad
// chunk and the number of calls before it, and every call it returned equals
// the original. Seeded, so a failure reproduces.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "sve/trace_reader.h"
#include "trace_samples.h"

namespace sve {
namespace {

struct Layout {
  uint64_t header = 0;
  std::vector<uint64_t> chunk_starts;  // and the file size as the last entry
};

Layout layout_of(const std::string& bytes) {
  Layout l;
  l.header = TraceReader::from_bytes(bytes).header().size;
  uint64_t at = l.header;
  while (at < bytes.size()) {
    l.chunk_starts.push_back(at);
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + at + 4, 4);
    at += 12 + length;
  }
  l.chunk_starts.push_back(at);
  return l;
}

class TraceCorruption : public ::testing::Test {
 protected:
  void SetUp() override {
    // Many chunks: small chunk size and repeated calls.
    for (int rep = 0; rep < 6; ++rep) {
      for (Call c : test::every_kind_calls()) {
        c.index = calls_.size();
        if (c.frame) c.frame = static_cast<uint64_t>(rep);
        calls_.push_back(std::move(c));
      }
    }
    bytes_ = test::trace_bytes(calls_, WriterOptions{200});
    layout_ = layout_of(bytes_);
    ASSERT_GT(layout_.chunk_starts.size(), 20u);
    // Calls in the chunks before each boundary: read the trace cut there.
    for (uint64_t start : layout_.chunk_starts) {
      const auto r = test::read_all(bytes_.substr(0, start));
      ASSERT_FALSE(r.error) << "cut at chunk boundary " << start << ": " << r.error->what();
      calls_before_.push_back(r.calls.size());
    }
    ASSERT_EQ(calls_before_.back(), calls_.size());
  }

  // The chunk holding byte `pos` (an index into chunk_starts).
  std::size_t chunk_of(uint64_t pos) const {
    std::size_t k = 0;
    while (k + 1 < layout_.chunk_starts.size() && layout_.chunk_starts[k + 1] <= pos) ++k;
    return k;
  }

  void expect_prefix(const test::ReadResult& r, const std::string& what) const {
    ASSERT_LE(r.calls.size(), calls_.size()) << what;
    for (std::size_t i = 0; i < r.calls.size(); ++i) ASSERT_EQ(r.calls[i], calls_[i]) << what << ": call #" << i;
  }

  // The reader must stop at chunk k, having returned exactly the calls before it.
  void expect_stops_at_chunk(const std::string& damaged, std::size_t k, const std::string& what) const {
    const auto r = test::read_all(damaged);
    ASSERT_TRUE(r.error) << what << ": no error";
    EXPECT_EQ(r.error->offset, layout_.chunk_starts[k]) << what << ": " << r.error->what();
    EXPECT_EQ(r.error->calls_read, calls_before_[k]) << what << ": " << r.error->what();
    EXPECT_EQ(r.calls.size(), calls_before_[k]) << what;
    EXPECT_NE(std::string(r.error->what()).find("byte " + std::to_string(layout_.chunk_starts[k])), std::string::npos)
        << what << ": the message names no offset: " << r.error->what();
    expect_prefix(r, what);
  }

  std::vector<Call> calls_;
  std::string bytes_;
  Layout layout_;
  std::vector<std::size_t> calls_before_;
};

TEST_F(TraceCorruption, CutAtEveryChunkBoundaryReadsTheCallsBeforeIt) {
  for (std::size_t k = 0; k < layout_.chunk_starts.size(); ++k) {
    const auto r = test::read_all(bytes_.substr(0, layout_.chunk_starts[k]));
    EXPECT_FALSE(r.error);
    expect_prefix(r, "cut at boundary " + std::to_string(k));
  }
}

TEST_F(TraceCorruption, CutInsideAChunkStopsAtThatChunk) {
  std::mt19937_64 rng(20261215);
  for (std::size_t k = 0; k + 1 < layout_.chunk_starts.size(); ++k) {
    const uint64_t begin = layout_.chunk_starts[k], end = layout_.chunk_starts[k + 1];
    for (uint64_t cut : {begin + 1, begin + 7, begin + 8, end - 1, begin + 1 + rng() % (end - begin - 1)}) {
      expect_stops_at_chunk(bytes_.substr(0, cut), k, "cut at " + std::to_string(cut));
    }
  }
}

TEST_F(TraceCorruption, CutInsideTheHeaderIsAHeaderError) {
  for (uint64_t cut = 0; cut < layout_.header; ++cut) {
    EXPECT_THROW(TraceReader::from_bytes(bytes_.substr(0, cut)), TraceError) << "cut at " << cut;
  }
}

TEST_F(TraceCorruption, FlippedBitStopsAtTheChunkHoldingIt) {
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 400; ++trial) {
    std::string damaged = bytes_;
    const uint64_t pos = rng() % damaged.size();
    damaged[pos] = static_cast<char>(damaged[pos] ^ (1 << (rng() % 8)));
    const std::string what = "bit flip at byte " + std::to_string(pos);
    if (pos < layout_.header) {
      EXPECT_THROW(TraceReader::from_bytes(damaged), TraceError) << what;
      continue;
    }
    expect_stops_at_chunk(damaged, chunk_of(pos), what);
  }
}

TEST(TraceCorruptionRandom, RandomFilesNeverCrashAndNameAnOffsetInsideTheFile) {
  std::mt19937_64 rng(7);
  const std::string valid = test::trace_bytes(test::every_kind_calls());
  const uint64_t header = TraceReader::from_bytes(valid).header().size;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = rng() % 2000;
    std::string bytes(n, '\0');
    for (char& b : bytes) b = static_cast<char>(rng());
    // Half keep a valid header so the chunk parser sees the noise.
    if (trial % 2) bytes = valid.substr(0, header) + bytes;
    try {
      const auto r = test::read_all(bytes);
      if (r.error) {
        EXPECT_LE(r.error->offset, bytes.size());
      }
    } catch (const TraceError& e) {
      EXPECT_LE(e.offset, bytes.size());
    }
  }
}

TEST(TraceCorruptionLimits, HugeLengthFieldIsRefusedWithoutAllocating) {
  std::string bytes = test::trace_bytes(test::every_kind_calls());
  const uint64_t first_chunk = TraceReader::from_bytes(bytes).header().size;
  const uint32_t huge = 0xFFFFFFF0u;
  std::memcpy(bytes.data() + first_chunk + 4, &huge, 4);
  const auto r = test::read_all(bytes);
  ASSERT_TRUE(r.error);
  EXPECT_EQ(r.error->offset, first_chunk);
  EXPECT_NE(std::string(r.error->what()).find("exceeds"), std::string::npos) << r.error->what();
}

TEST(TraceCorruptionLimits, NotATraceSaysSo) {
  try {
    TraceReader::from_bytes("PNG\x89 this is not a trace at all");
    FAIL() << "no error";
  } catch (const TraceError& e) {
    EXPECT_EQ(e.offset, 0u);
    EXPECT_NE(std::string(e.what()).find("magic"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace sve
