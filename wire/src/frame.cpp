// Framing: header + payload + CRC, the stream deframer, the board's reply
// cache and the one-line printer. The payload codecs are generated
// (packets.cpp); everything here is independent of the packet list.
#include "wire/frame.h"

#include <cstdio>
#include <cstring>

#include "wire/crc32.h"
#include "wire_codec.h"

namespace wire {

// ---------------------------------------------------------------- helpers

bool reject(Fault* why, ErrorCode code, uint32_t offset, uint32_t detail, const char* fmt, ...) {
  if (why) {
    why->code = code;
    why->offset = offset;
    why->detail = detail;
    va_list ap;
    va_start(ap, fmt);
    std::vsnprintf(why->reason, sizeof why->reason, fmt, ap);
    va_end(ap);
  }
  return false;
}

void put_str(uint8_t* at, const char* s, uint32_t bytes) {
  const size_t n = strnlen(s, bytes);
  std::memcpy(at, s, n);
  std::memset(at + n, 0, bytes - n);
}

void get_str(const uint8_t* at, char* s, uint32_t bytes) {
  std::memcpy(s, at, bytes);
  s[bytes] = '\0';
}

void Printer::add(const char* fmt, ...) {
  if (len + 1 >= cap) return;
  va_list ap;
  va_start(ap, fmt);
  const int n = std::vsnprintf(out + len, cap - len, fmt, ap);
  va_end(ap);
  if (n > 0) len = len + static_cast<uint32_t>(n) < cap ? len + static_cast<uint32_t>(n) : cap - 1;
}

void Printer::bytes(const char* label, const Bytes& b) {
  add("%s%u bytes", label, static_cast<unsigned>(b.size));
  constexpr uint32_t kShown = 8;
  for (uint32_t i = 0; i < b.size && i < kShown; ++i) add(i ? " %02x" : " [%02x", b.data[i]);
  if (b.size) add(b.size > kShown ? " ...]" : "]");
}

void Printer::text(const char* label, const Bytes& b) {
  add("%s'", label);
  for (uint32_t i = 0; i < b.size; ++i) {
    const uint8_t c = b.data[i];
    if (c >= 0x20 && c < 0x7F && c != '\'' && c != '\\') add("%c", c);
    else add("\\x%02x", c);
  }
  add("'");
}

uint32_t Printer::fault(const Fault& why) {
  add(" <malformed: %s>", why.reason);
  return len;
}

namespace {

const char* direction_name(Direction d) { return d == Direction::reply ? "reply" : "request"; }

bool check_shape(const Frame& f, const Shape& s, const char* what, const char* dir, Fault* why) {
  const uint32_t n = f.payload_bytes;
  const uint32_t var = n >= s.fixed ? n - s.fixed : 0;
  const bool ok = s.unit == 0 ? n == s.fixed : n >= s.fixed && var % s.unit == 0 && var / s.unit <= s.max;
  if (ok) return true;
  if (s.unit == 0)
    return reject(why, ErrorCode::bad_length, 6, n, "payload length %u != %u for %s %s", static_cast<unsigned>(n),
                  static_cast<unsigned>(s.fixed), what, dir);
  return reject(why, ErrorCode::bad_length, 6, n, "payload length %u not %u + k*%u (k <= %u) for %s %s",
                static_cast<unsigned>(n), static_cast<unsigned>(s.fixed), static_cast<unsigned>(s.unit),
                static_cast<unsigned>(s.max), what, dir);
}

}  // namespace

bool expect(const Frame& f, Type t, Direction dir, Fault* why) {
  if (f.type != static_cast<uint8_t>(t))
    return reject(why, ErrorCode::unknown_type, 3, f.type, "type %u is not %s", f.type, to_string(t));
  if (f.is_reply() != (dir == Direction::reply))
    return reject(why, ErrorCode::bad_field, 4, f.flags, "%s frame where a %s %s was expected",
                  f.is_reply() ? "reply" : "request", to_string(t), direction_name(dir));
  if (f.is_error())
    return reject(why, ErrorCode::bad_field, 4, f.flags, "error reply where a %s %s was expected", to_string(t),
                  direction_name(dir));
  return check_shape(f, *shape_of(f.type, dir), to_string(t), direction_name(dir), why);
}

bool expect_error(const Frame& f, Fault* why) {
  if (!f.is_reply() || !f.is_error())
    return reject(why, ErrorCode::bad_field, 4, f.flags, "flags 0x%02x are not an error reply", f.flags);
  return check_shape(f, kErrorShape, "error", "reply", why);
}

bool check_payload(const Frame& f, Fault* why) {
  if (f.is_error()) return expect_error(f, why);
  if (!is_known_type(f.type)) return reject(why, ErrorCode::unknown_type, 3, f.type, "unknown type %u", f.type);
  return expect(f, static_cast<Type>(f.type), f.is_reply() ? Direction::reply : Direction::request, why);
}

// ---------------------------------------------------------------- frames

uint32_t seal_frame(uint8_t* out, uint8_t type, uint8_t flags, uint32_t seq, uint32_t payload_bytes) {
  put_u16(out, kMagic);
  out[2] = kVersion;
  out[3] = type;
  out[4] = flags;
  out[5] = 0;
  put_u16(out + 6, static_cast<uint16_t>(payload_bytes));
  put_u32(out + 8, seq);
  const uint32_t body = kHeaderBytes + payload_bytes;
  put_u32(out + body, crc32(out, body));
  return body + kCrcBytes;
}

namespace {

// The header checks shared by parse_frame and the stream deframer, which
// must decide from the header alone how many bytes the frame claims.
bool check_header(const uint8_t* b, Fault* why) {
  if (get_u16(b) != kMagic)
    return reject(why, ErrorCode::bad_length, 0, get_u16(b), "magic 0x%04x != 0x%04x", get_u16(b), kMagic);
  // HELLO's layout never changes: another version's HELLO must get an
  // answer (bad_version naming both), not silence (packets.toml [frame]).
  if (b[2] != kVersion && b[3] != static_cast<uint8_t>(Type::hello))
    return reject(why, ErrorCode::bad_version, 2, kVersion, "version %u, this end speaks %u", b[2], kVersion);
  if (b[4] & ~kFlagsKnown)
    return reject(why, ErrorCode::bad_field, 4, b[4], "unknown flag bits 0x%02x", b[4] & ~kFlagsKnown);
  if (b[5] != 0) return reject(why, ErrorCode::bad_field, 5, b[5], "reserved header byte %u != 0", b[5]);
  if (get_u16(b + 6) > kMaxPayload)
    return reject(why, ErrorCode::bad_length, 6, get_u16(b + 6), "payload length %u above the maximum %u",
                  get_u16(b + 6), kMaxPayload);
  return true;
}

bool check_crc(const uint8_t* b, uint32_t payload_bytes, Fault* why) {
  const uint32_t body = kHeaderBytes + payload_bytes;
  const uint32_t computed = crc32(b, body), stored = get_u32(b + body);
  if (computed == stored) return true;
  return reject(why, ErrorCode::bad_crc, body, computed, "CRC 0x%08x stored, 0x%08x computed over %u bytes",
                static_cast<unsigned>(stored), static_cast<unsigned>(computed), static_cast<unsigned>(body));
}

void fill(const uint8_t* b, Frame* out) {
  out->version = b[2];
  out->type = b[3];
  out->flags = b[4];
  out->seq = get_u32(b + 8);
  out->payload = b + kHeaderBytes;
  out->payload_bytes = get_u16(b + 6);
}

}  // namespace

bool parse_frame(const uint8_t* bytes, uint32_t len, Frame* out, Fault* why) {
  if (len < kHeaderBytes + kCrcBytes)
    return reject(why, ErrorCode::bad_length, 0, len, "%u bytes, shorter than an empty frame (%u)",
                  static_cast<unsigned>(len), static_cast<unsigned>(kHeaderBytes + kCrcBytes));
  if (!check_header(bytes, why)) return false;
  const uint32_t payload = get_u16(bytes + 6);
  if (len != kHeaderBytes + payload + kCrcBytes)
    return reject(why, ErrorCode::bad_length, 6, payload, "%u bytes for a frame announcing a %u-byte payload",
                  static_cast<unsigned>(len), static_cast<unsigned>(payload));
  if (!check_crc(bytes, payload, why)) return false;
  fill(bytes, out);
  return true;
}

// ---------------------------------------------------------------- stream

void FrameReader::compact() {
  if (consumed_pending_) {
    begin_ += pending_bytes_;
    consumed_pending_ = false;
  }
  if (begin_ == end_) {
    begin_ = end_ = 0;
  } else if (begin_ > 0) {
    std::memmove(buf_, buf_ + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
}

uint8_t* FrameReader::space(uint32_t* room) {
  compact();
  *room = kBufferBytes - end_;
  return buf_ + end_;
}

void FrameReader::commit(uint32_t n) { end_ += n <= kBufferBytes - end_ ? n : kBufferBytes - end_; }

uint32_t FrameReader::feed(const uint8_t* bytes, uint32_t n) {
  uint32_t room = 0;
  uint8_t* at = space(&room);
  const uint32_t take = n < room ? n : room;
  if (take) std::memcpy(at, bytes, take);
  commit(take);
  return take;
}

void FrameReader::clear() {
  begin_ = end_ = 0;
  consumed_pending_ = false;
}

FrameReader::Result FrameReader::next(Frame* out, Fault* why) {
  if (consumed_pending_) {
    begin_ += pending_bytes_;
    consumed_pending_ = false;
  }
  const uint8_t* b = buf_ + begin_;
  const uint32_t have = end_ - begin_;
  // Where the next magic starts; everything before it is garbage.
  // (A lone last byte that could begin the magic is kept for the next read.)
  constexpr uint8_t kLo = kMagic & 0xFF, kHi = kMagic >> 8;
  uint32_t start = 0;
  while (start < have && !(b[start] == kLo && (start + 1 == have || b[start + 1] == kHi))) ++start;
  if (start > 0) {
    begin_ += start;
    reject(why, ErrorCode::bad_length, 0, start, "skipped %u bytes before a frame magic", static_cast<unsigned>(start));
    return Result::skipped;
  }
  if (have < kHeaderBytes) return Result::need_more;
  Fault header;
  if (!check_header(b, &header)) {
    // A magic that starts no valid header: drop its first byte and rescan.
    begin_ += 1;
    reject(why, header.code, header.offset, 1, "skipped 1 byte: %s", header.reason);
    return Result::skipped;
  }
  const uint32_t payload = get_u16(b + 6);
  const uint32_t total = kHeaderBytes + payload + kCrcBytes;
  if (have < total) return Result::need_more;
  Fault crc;
  if (!check_crc(b, payload, &crc)) {
    begin_ += 1;
    reject(why, ErrorCode::bad_crc, crc.offset, 1, "skipped 1 byte: %s", crc.reason);
    return Result::skipped;
  }
  fill(b, out);
  consumed_pending_ = true;
  pending_bytes_ = total;
  return Result::frame;
}

// ---------------------------------------------------------------- reply cache

ReplyCache::Verdict ReplyCache::admit(const Frame& request, Fault* why) {
  if (!opened_ && request.type != static_cast<uint8_t>(Type::hello)) {
    reject(why, ErrorCode::hello_required, 3, request.type, "%s before HELLO",
           is_known_type(request.type) ? to_string(static_cast<Type>(request.type)) : "request");
    return Verdict::reject;
  }
  if (have_reply_ && request.seq == last_seq_) return Verdict::replay;
  // HELLO may (re)open with any number; everything else must be the next one.
  if (request.type != static_cast<uint8_t>(Type::hello) && request.seq != last_seq_ + 1) {
    reject(why, ErrorCode::seq_out_of_order, 8, last_seq_ + 1, "seq %u, expected %u (or %u again)",
           static_cast<unsigned>(request.seq), static_cast<unsigned>(last_seq_ + 1), static_cast<unsigned>(last_seq_));
    return Verdict::reject;
  }
  return Verdict::execute;
}

void ReplyCache::remember(uint32_t seq, const uint8_t* frame, uint32_t bytes) {
  // The sequence advances even when the reply is too large to keep (it never
  // is: a reply is at most kMaxFrameBytes); then a retransmission re-executes.
  last_seq_ = seq;
  have_reply_ = bytes <= sizeof reply_ && bytes >= kHeaderBytes + kCrcBytes;
  if (have_reply_) {
    std::memcpy(reply_, frame, bytes);
    reply_bytes_ = bytes;
    // Replays carry the retransmit flag; set it once here, with its CRC.
    reply_[4] |= kFlagRetransmit;
    put_u32(reply_ + bytes - kCrcBytes, crc32(reply_, bytes - kCrcBytes));
  }
  if (bytes >= kHeaderBytes && frame[3] == static_cast<uint8_t>(Type::hello) && !(frame[4] & kFlagError))
    opened_ = true;
}

const uint8_t* ReplyCache::replay(uint32_t* bytes) {
  *bytes = have_reply_ ? reply_bytes_ : 0;
  return have_reply_ ? reply_ : nullptr;
}

void ReplyCache::clear() {
  opened_ = false;
  have_reply_ = false;
  last_seq_ = 0;
  reply_bytes_ = 0;
}

// ---------------------------------------------------------------- printer

uint32_t format_frame(const Frame& f, char* out, uint32_t out_bytes) {
  if (out_bytes == 0) return 0;
  out[0] = '\0';
  Printer o{out, 0, out_bytes};
  const char* name = is_known_type(f.type) ? to_string(static_cast<Type>(f.type)) : "?";
  o.add("%s ", f.is_reply() ? "rep" : "req");
  if (f.is_error()) o.add("ERROR(%s)", name);
  else if (is_known_type(f.type)) o.add("%s", name);
  else o.add("type%u", f.type);
  o.add(" seq %u", static_cast<unsigned>(f.seq));
  if (f.is_retransmit()) o.add(" retransmit");
  return format_payload(f, out, o.len, out_bytes);
}

}  // namespace wire
