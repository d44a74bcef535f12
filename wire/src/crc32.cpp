// CRC-32, slicing by 8: eight 256-entry tables, built at compile time, fold
// eight bytes per step. Little-endian loads by bytes, so ARM and x86 builds
// compute the same value from the same bytes. On x86-64 hosts with PCLMULQDQ
// runs of 64 bytes and more are folded by carry-less multiplication instead
// (host tools checksum whole traces: 37 MB per lit_mesh replay).
#include "wire/crc32.h"

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace wire {
namespace {

struct Tables {
  uint32_t t[8][256];
};

constexpr Tables make_tables() {
  Tables s{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
    s.t[0][i] = c;
  }
  for (uint32_t i = 0; i < 256; ++i)
    for (int k = 1; k < 8; ++k) s.t[k][i] = (s.t[k - 1][i] >> 8) ^ s.t[0][s.t[k - 1][i] & 0xFF];
  return s;
}
constexpr Tables kTables = make_tables();

#if defined(__x86_64__)
// Folding by carry-less multiplication (Gopal et al., "Fast CRC Computation
// for Generic Polynomials Using PCLMULQDQ Instruction", Intel, 2009), in the
// bit-reflected domain: four 128-bit lanes fold 64 bytes per step, then one
// lane 16, then 128 -> 64 -> 32 bits and a Barrett reduction. The constants
// are x^k mod P (bit-reflected, shifted) for the folding distances k of
// 512 +- 32, 128 +- 32 and 64 bits, and for Barrett P' and u = x^64 / P.
// n >= 64 and a multiple of 16; crc is the register (not inverted).
__attribute__((target("pclmul"))) __m128i fold(__m128i x, __m128i k, __m128i next) {
  return _mm_xor_si128(_mm_xor_si128(_mm_clmulepi64_si128(x, k, 0x00), _mm_clmulepi64_si128(x, k, 0x11)), next);
}

__m128i load(const uint8_t* q) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(q)); }

__attribute__((target("pclmul"))) uint32_t fold_clmul(const uint8_t* p, std::size_t n, uint32_t crc) {
  const __m128i k512 = _mm_set_epi64x(0x1c6e41596, 0x154442bd4);
  const __m128i k128 = _mm_set_epi64x(0x0ccaa009e, 0x1751997d0);
  const __m128i k64 = _mm_set_epi64x(0, 0x163cd6124);
  const __m128i barrett = _mm_set_epi64x(0x1f7011641, 0x1db710641);
  const __m128i low32 = _mm_set_epi32(0, 0, 0, -1);
  __m128i x0 = _mm_xor_si128(load(p), _mm_cvtsi32_si128(static_cast<int>(crc)));
  __m128i x1 = load(p + 16), x2 = load(p + 32), x3 = load(p + 48);
  for (p += 64, n -= 64; n >= 64; p += 64, n -= 64) {
    x0 = fold(x0, k512, load(p));
    x1 = fold(x1, k512, load(p + 16));
    x2 = fold(x2, k512, load(p + 32));
    x3 = fold(x3, k512, load(p + 48));
  }
  x0 = fold(fold(fold(x0, k128, x1), k128, x2), k128, x3);
  for (; n >= 16; p += 16, n -= 16) x0 = fold(x0, k128, load(p));
  // 128 -> 64 bits (appending 32 zero bits), 64 -> 32, then Barrett.
  x0 = _mm_xor_si128(_mm_srli_si128(x0, 8), _mm_clmulepi64_si128(k128, x0, 0x01));
  x0 = _mm_xor_si128(_mm_srli_si128(x0, 4), _mm_clmulepi64_si128(_mm_and_si128(x0, low32), k64, 0x00));
  const __m128i t = _mm_clmulepi64_si128(_mm_and_si128(x0, low32), barrett, 0x10);
  x0 = _mm_xor_si128(x0, _mm_clmulepi64_si128(_mm_and_si128(t, low32), barrett, 0x00));
  return static_cast<uint32_t>(_mm_cvtsi128_si32(_mm_srli_si128(x0, 4)));
}

// A static initialiser may run before libgcc's own CPU detection: init first.
const bool kHasClmul = (__builtin_cpu_init(), __builtin_cpu_supports("pclmul"));
#endif

}  // namespace

uint32_t crc32(const void* data, std::size_t size, uint32_t crc) {
  const auto* p = static_cast<const uint8_t*>(data);
  const auto& t = kTables.t;
  crc = ~crc;
#if defined(__x86_64__)
  if (size >= 64 && kHasClmul) {
    const std::size_t bulk = size & ~std::size_t{15};
    crc = fold_clmul(p, bulk, crc);
    p += bulk;
    size -= bulk;
  }
#endif
  for (; size >= 8; size -= 8, p += 8) {
    const uint32_t lo = crc ^ (static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 |
                               static_cast<uint32_t>(p[2]) << 16 | static_cast<uint32_t>(p[3]) << 24);
    crc = t[7][lo & 0xFF] ^ t[6][(lo >> 8) & 0xFF] ^ t[5][(lo >> 16) & 0xFF] ^ t[4][lo >> 24] ^ t[3][p[4]] ^
          t[2][p[5]] ^ t[1][p[6]] ^ t[0][p[7]];
  }
  for (; size; --size) crc = t[0][(crc ^ *p++) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

}  // namespace wire
