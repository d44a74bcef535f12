// The library against the benchmark's straightforward peer (bench/
// cachesim_peer.h, a linear-search stack per set as in Dinero IV): equal
// counts on the rasterizer-shaped workload for every organisation, LRU and
// FIFO, and every write policy, including the large fully associative
// cache that goes through the hash index.
#include <gtest/gtest.h>

#include <string>

#include "cachesim/system.h"
#include "cachesim_peer.h"
#include "cachesim_workload.h"

namespace cachesim {
namespace {

struct PeerCase {
  const char* name;
  uint64_t size;
  uint32_t line, assoc;
  Replacement replacement;
  bool write_back;
  WriteAllocate allocate;
};

const PeerCase kPeerCases[] = {
    {"direct_8k_lru_wb_wa", 8192, 32, 1, Replacement::lru, true, WriteAllocate::always},
    {"4way_8k_fifo_wt_nwa", 8192, 32, 4, Replacement::fifo, false, WriteAllocate::never},
    {"4way_16k_lru_wb_nofetch", 16384, 16, 4, Replacement::lru, true, WriteAllocate::nofetch},
    {"16way_4k_fifo_wb_wa", 4096, 16, 16, Replacement::fifo, true, WriteAllocate::always},
    {"full_32k_32_lru_wb_wa", 32768, 32, 0, Replacement::lru, true, WriteAllocate::always},
    {"full_8k_16_fifo_wt_wa", 8192, 16, 0, Replacement::fifo, false, WriteAllocate::always},
};

class PeerEquality : public testing::TestWithParam<PeerCase> {};

TEST_P(PeerEquality, LibraryCountsEqualTheStraightforwardPeer) {
  const PeerCase& k = GetParam();
  Config c;
  c.size = k.size;
  c.line = k.line;
  c.assoc = k.assoc;
  c.replacement = k.replacement;
  c.write_back = k.write_back;
  c.write_allocate = k.allocate;
  AnyCache ours(c);
  cachesim_peer::PeerCache peer(c);
  auto refs = cachesim_bench::raster_workload(150'000, 7);
  // Accesses that span lines, too: every 97th access becomes 24 bytes long.
  for (size_t i = 0; i < refs.size(); i += 97) refs[i].size = 24;
  for (const Ref& r : refs) {
    ours.feed(r);
    peer.access(r.addr, access_type(r.kind), r.size);
  }
  ours.copy_back();
  peer.copy_back_all();
  EXPECT_EQ(ours.stats(), peer.stats());
  EXPECT_GT(ours.stats().total_misses(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Cachesim, PeerEquality, testing::ValuesIn(kPeerCases),
                         [](const testing::TestParamInfo<PeerCase>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace cachesim
