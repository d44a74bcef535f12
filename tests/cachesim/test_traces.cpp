// Trace formats: din as Dinero IV reads it (labels, 4-byte rounding, the
// optional size field), its strict and extended variants, the binary
// format's round trip, and errors that name the file, line or byte offset.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "cachesim/trace.h"

namespace cachesim {
namespace {

std::vector<Ref> parse(const std::string& text, TraceFormat f = TraceFormat::din) {
  return read_all(*TraceReader::from_string(text, f, "t.din"));
}

std::string error_of(const std::string& text, TraceFormat f = TraceFormat::din) {
  try {
    parse(text, f);
  } catch (const TraceError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Din, RecordsWithoutSizeAreRoundedToFourBytesAsDineroDoes) {
  const auto refs = parse("0 1003\n1 0x2000\n2 abcd\n3 10\n4 20\n5 0X30\n");
  ASSERT_EQ(refs.size(), 6u);
  EXPECT_EQ(refs[0], (Ref{0x1000, 4, RefKind::read, 0}));
  EXPECT_EQ(refs[1], (Ref{0x2000, 4, RefKind::write, 0}));
  EXPECT_EQ(refs[2], (Ref{0xabcc, 4, RefKind::ifetch, 0}));
  EXPECT_EQ(refs[3].kind, RefKind::misc);
  EXPECT_EQ(refs[4].kind, RefKind::copy_back);
  EXPECT_EQ(refs[5], (Ref{0x30, 4, RefKind::invalidate, 0}));
}

TEST(Din, ASizeFieldGivesTheExactAddressAndSize) {
  const auto refs = parse("0 1003 2\n1\t0x2001\t0x10  trailing words\r\n4 0 0\n");
  ASSERT_EQ(refs.size(), 3u);
  EXPECT_EQ(refs[0], (Ref{0x1003, 2, RefKind::read, 0}));
  EXPECT_EQ(refs[1], (Ref{0x2001, 16, RefKind::write, 0}));
  EXPECT_EQ(refs[2], (Ref{0, 0, RefKind::copy_back, 0}));  // size 0: the whole cache
}

TEST(Din, DinerosStrictFormatIgnoresEverythingAfterTheAddress) {
  const auto refs = parse("0 1003 this is a comment\n", TraceFormat::dinero_din);
  ASSERT_EQ(refs.size(), 1u);
  EXPECT_EQ(refs[0], (Ref{0x1000, 4, RefKind::read, 0}));
}

TEST(Din, ExtendedFormatTakesALetterAndAHexSize) {
  const auto refs = parse("r 10 4\nw 0x20 8\ni 30 2\nm 40 1\nc 0 0\nv 50 10\n", TraceFormat::dinero_ext);
  ASSERT_EQ(refs.size(), 6u);
  EXPECT_EQ(refs[1], (Ref{0x20, 8, RefKind::write, 0}));
  EXPECT_EQ(refs[5], (Ref{0x50, 16, RefKind::invalidate, 0}));
}

TEST(Din, MalformedLineNamesFileLineAndText) {
  EXPECT_EQ(error_of("0 10\n0 zz\n"), "t.din:2: address 'zz' is not hexadecimal: '0 zz'");
  EXPECT_EQ(error_of("0 10\n\n"), "t.din:2: empty line (a record is 'label address [size]'): ''");
  EXPECT_EQ(error_of("7 10\n"), "t.din:1: label 7 is not one of 0..5: '7 10'");
  EXPECT_EQ(error_of("0\n"), "t.din:1: missing address: '0'");
  EXPECT_EQ(error_of("0 10 0\n"), "t.din:1: size 0 for a demand access: '0 10 0'");
  EXPECT_EQ(error_of("0 10 4q\n"), "t.din:1: size '4q' is not hexadecimal: '0 10 4q'");
  EXPECT_EQ(error_of("x 10 4\n", TraceFormat::dinero_ext), "t.din:1: access type 'x' is not one of r w i m c v: 'x 10 4'");
  EXPECT_EQ(error_of("0 12345678901234567\n"), "t.din:1: address is wider than 64 bits: '0 12345678901234567'");
}

// The cache splits an access at line boundaries up to its last byte; one
// whose last byte lies past 2^64 - 1 would have it walk the address space.
TEST(Din, AnAccessRunningPastTheTopOfTheAddressSpaceIsRefused) {
  EXPECT_EQ(error_of("0 fffffffffffffffe 4\n"),
            "t.din:1: size 4 at address 0xfffffffffffffffe runs past the top of the 64-bit address space: "
            "'0 fffffffffffffffe 4'");
  EXPECT_EQ(parse("0 fffffffffffffffc 4\n").size(), 1u);  // ends on the last byte: fine
}

TEST(Din, LastLineWithoutNewlineIsARecord) {
  EXPECT_EQ(parse("0 10\n1 20").size(), 2u);
}

std::string temp_path(const std::string& name) {
  return testing::TempDir() + "cachesim_" + name;
}

TEST(Binary, DinToBinaryToDinRoundTripsEveryRecord) {
  const std::vector<Ref> refs = {{0x1000, 4, RefKind::read, 0}, {0xFFFFFFFF0ull, 64, RefKind::write, 0},
                                 {7, 1, RefKind::ifetch, 0},     {0, 0, RefKind::invalidate, 0}};
  const std::string bin = temp_path("rt.cst"), din = temp_path("rt.din");
  {
    TraceWriter w(bin, TraceFormat::binary);
    w.write(refs);
    w.commit();
  }
  auto r = TraceReader::open(bin);  // detected from the magic
  EXPECT_EQ(r->format(), TraceFormat::binary);
  const std::vector<Ref> back = read_all(*r);
  EXPECT_EQ(back, refs);
  {
    TraceWriter w(din, TraceFormat::din);
    w.write(back);
    w.commit();
  }
  EXPECT_EQ(read_all(*TraceReader::open(din)), refs);
  std::remove(bin.c_str());
  std::remove(din.c_str());
}

std::string binary_error(const std::string& bytes) {
  const std::string path = temp_path("bad.cst");
  std::ofstream(path, std::ios::binary) << bytes;
  try {
    read_all(*TraceReader::open(path, TraceFormat::binary));
  } catch (const TraceError& e) {
    std::remove(path.c_str());
    return std::string(e.what()).substr(path.size() + 2);
  }
  std::remove(path.c_str());
  return "no error";
}

std::string header() { return std::string("CSIMTRC\n\x01\x00\x0c\x00\x00\x00\x00\x00", 16); }
std::string record(uint8_t kind, uint16_t size) {
  std::string r(12, '\0');
  r[8] = static_cast<char>(size & 0xFF);
  r[9] = static_cast<char>(size >> 8);
  r[10] = static_cast<char>(kind);
  return r;
}

TEST(Binary, DamageIsReportedWithItsByteOffset) {
  EXPECT_EQ(binary_error("not a trace at all"), "byte offset 0: not a cachesim binary trace (no 'CSIMTRC' magic)");
  EXPECT_EQ(binary_error(header().substr(0, 12)), "byte offset 12: header truncated (12 of 16 bytes)");
  std::string v2 = header();
  v2[8] = 2;
  EXPECT_EQ(binary_error(v2), "byte offset 8: version 2 is not supported (this reader reads version 1)");
  EXPECT_EQ(binary_error(header() + record(0, 4) + record(9, 4)), "byte offset 38: record 1: kind 9 is not one of 0..5");
  EXPECT_EQ(binary_error(header() + record(1, 0)), "byte offset 24: record 0: size 0 for a demand access");
  EXPECT_EQ(binary_error(header() + record(0, 4) + "\x01\x02\x03"), "byte offset 28: record truncated (3 of 12 bytes)");
  std::string top = record(0, 0x5A);
  for (int i = 0; i < 8; ++i) top[i] = '\xFF';
  EXPECT_EQ(binary_error(header() + top),
            "byte offset 16: record 0: size 90 at address 0xffffffffffffffff runs past the top of the 64-bit address space");
}

TEST(Writer, AbandonedWriterLeavesNoFileAndDinRefusesStreamTags) {
  const std::string path = temp_path("abandoned.din");
  std::remove(path.c_str());
  {
    TraceWriter w(path, TraceFormat::din);
    EXPECT_THROW(w.write(std::vector<Ref>{{0, 4, RefKind::read, 3}}), TraceError);
  }
  EXPECT_FALSE(std::ifstream(path).good());
}

}  // namespace
}  // namespace cachesim
