// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320: zlib's and PNG's), the
// checksum of every wire frame. Firmware style: constexpr tables in .rodata,
// no allocation. Slicing by 8 (eight tables fold eight bytes per step): the
// host checksums every burst it sends, so this is on the frame path; x86-64
// hosts fold long runs with PCLMULQDQ (src/crc32.cpp), same values.
#pragma once

#include <cstddef>
#include <cstdint>

namespace wire {

// crc is the running value of a previous call (0 to start), so a frame can be
// checksummed in pieces: crc32(b, nb, crc32(a, na)) == crc32(a+b, na+nb).
uint32_t crc32(const void* data, std::size_t size, uint32_t crc = 0);

}  // namespace wire
