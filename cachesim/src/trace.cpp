// Trace readers and writers (formats in trace.h and docs/CACHESIM.md).
// Input is read in 1 MiB chunks and parsed in place; errors name the file
// and the line (text) or byte offset (binary) so the trace can be fixed.
#include "cachesim/trace.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace cachesim {

namespace {

constexpr size_t kChunkBytes = size_t{1} << 20;

std::string quote(std::string_view text) {
  constexpr size_t kMax = 80;
  std::string q = "'";
  q += text.size() > kMax ? std::string(text.substr(0, kMax)) + "..." : std::string(text);
  q += "'";
  return q;
}

// Bytes of a file (or of a string) with a refillable window.
class Source {
 public:
  Source(std::FILE* file, bool owned, std::string name) : file_(file), owned_(owned), name_(std::move(name)) {
    buf_.resize(kChunkBytes);
  }
  Source(std::string text, std::string name) : buf_(text.begin(), text.end()), end_(buf_.size()), eof_(true), name_(std::move(name)) {}
  ~Source() {
    if (owned_ && file_ != nullptr) std::fclose(file_);
  }
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;

  // Makes at least `n` bytes available from pos() unless the input ends
  // first; returns how many are available.
  size_t want(size_t n) {
    while (end_ - pos_ < n && !eof_) refill();
    return end_ - pos_;
  }
  // Reads more input, keeping the unconsumed bytes; false at end of input.
  bool refill() {
    if (eof_) return false;
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    consumed_ += pos_;
    end_ -= pos_;
    pos_ = 0;
    if (end_ == buf_.size()) buf_.resize(buf_.size() * 2);
    const size_t got = std::fread(buf_.data() + end_, 1, buf_.size() - end_, file_);
    if (got == 0) {
      if (std::ferror(file_)) throw TraceError(name_ + ": read error: " + std::strerror(errno));
      eof_ = true;
    }
    end_ += got;
    return got != 0;
  }
  const char* data() const { return buf_.data() + pos_; }
  size_t available() const { return end_ - pos_; }
  void consume(size_t n) { pos_ += n; }
  bool at_eof() const { return eof_ && pos_ == end_; }
  bool eof() const { return eof_; }
  uint64_t offset() const { return consumed_ + pos_; }  // of data() in the input
  const std::string& name() const { return name_; }

 private:
  std::FILE* file_ = nullptr;
  bool owned_ = false;
  std::vector<char> buf_;
  size_t pos_ = 0, end_ = 0;
  bool eof_ = false;
  uint64_t consumed_ = 0;
  std::string name_;
};

std::unique_ptr<Source> open_source(const std::string& path) {
  if (path == "-") return std::make_unique<Source>(stdin, false, "<stdin>");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw TraceError(path + ": cannot open: " + std::strerror(errno));
  return std::make_unique<Source>(f, true, path);
}

bool is_blank(char c) { return c == ' ' || c == '\t'; }

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// One hexadecimal field at p (optional 0x), ending at a blank or `end`.
// Returns an error text, empty on success.
std::string parse_hex(const char*& p, const char* end, uint64_t& value, const char* what) {
  const char* start = p;
  if (end - p >= 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) p += 2;
  const char* digits = p;
  value = 0;
  for (; p < end && !is_blank(*p); ++p) {
    const int d = hex_digit(*p);
    if (d < 0) return std::string(what) + " " + quote(std::string_view(start, std::find_if(p, end, is_blank) - start)) + " is not hexadecimal";
    if (value >> 60) return std::string(what) + " is wider than 64 bits";
    value = value << 4 | static_cast<uint64_t>(d);
  }
  if (p == digits) return std::string("missing ") + what;
  return {};
}

// An access whose last byte lies past 2^64 - 1 has no lines to split it
// into (the cache would walk the whole address space); readers refuse it.
std::string wraps(uint64_t addr, uint64_t size) {
  if (size == 0 || addr <= UINT64_MAX - (size - 1)) return {};
  char at[24];
  std::snprintf(at, sizeof at, "0x%llx", static_cast<unsigned long long>(addr));
  return "size " + std::to_string(size) + " at address " + at + " runs past the top of the 64-bit address space";
}

void skip_blanks(const char*& p, const char* end) {
  while (p < end && is_blank(*p)) ++p;
}

// Parses one line [p, end) (no newline) of a text format into `r`.
std::string parse_din_line(const char* p, const char* end, TraceFormat format, Ref& r) {
  skip_blanks(p, end);
  if (p == end) return "empty line (a record is 'label address [size]')";
  if (format == TraceFormat::dinero_ext) {
    static constexpr std::string_view kLetters = "rwimcv";
    const size_t k = kLetters.find(*p);
    if (k == std::string_view::npos || (p + 1 < end && !is_blank(p[1])))
      return "access type " + quote(std::string_view(p, std::find_if(p, end, is_blank) - p)) +
             " is not one of r w i m c v";
    r.kind = static_cast<RefKind>(k);
    ++p;
  } else {
    uint64_t label = 0;
    if (std::string e = parse_hex(p, end, label, "label"); !e.empty()) return e;
    if (label >= kRefKinds) return "label " + std::to_string(label) + " is not one of 0..5";
    r.kind = static_cast<RefKind>(label);
  }
  skip_blanks(p, end);
  if (p == end) return "missing address";
  uint64_t addr = 0;
  if (std::string e = parse_hex(p, end, addr, "address"); !e.empty()) return e;
  skip_blanks(p, end);
  r.stream = 0;
  const bool sized = format == TraceFormat::dinero_ext || (format == TraceFormat::din && p != end);
  if (!sized) {
    // Dinero IV: "addresses are silently rounded down to a multiple of 4
    // bytes, and the data size for reads and writes is always 4 bytes".
    r.addr = addr & ~uint64_t{3};
    r.size = 4;
    return {};
  }
  if (p == end) return "missing size";
  uint64_t size = 0;
  if (std::string e = parse_hex(p, end, size, "size"); !e.empty()) return e;
  if (size > 0xFFFFFFFFu) return "size " + std::to_string(size) + " is larger than 4 GiB";
  if (size == 0 && is_demand(r.kind)) return "size 0 for a demand access";
  if (std::string e = wraps(addr, size); !e.empty()) return e;
  r.addr = addr;
  r.size = static_cast<uint32_t>(size);
  return {};
}

class DinReader final : public TraceReader {
 public:
  DinReader(std::unique_ptr<Source> source, TraceFormat format) : TraceReader(format), src_(std::move(source)) {}

  size_t read(std::span<Ref> out) override {
    size_t n = 0;
    while (n < out.size()) {
      const char* begin = src_->data();
      // An empty source may have no buffer at all (data() null), which memchr may not see.
      const void* nl = src_->available() ? std::memchr(begin, '\n', src_->available()) : nullptr;
      if (nl == nullptr) {
        if (!src_->eof()) {
          src_->refill();
          continue;
        }
        if (src_->available() == 0) break;  // end of input after a newline
      }
      const char* end = nl != nullptr ? static_cast<const char*>(nl) : begin + src_->available();
      const size_t consumed = end - begin + (nl != nullptr ? 1 : 0);
      if (end > begin && end[-1] == '\r') --end;
      ++line_;
      if (std::string e = parse_din_line(begin, end, format(), out[n]); !e.empty())
        throw TraceError(src_->name() + ":" + std::to_string(line_) + ": " + e + ": " + quote(std::string_view(begin, end - begin)));
      src_->consume(consumed);
      ++n;
    }
    return n;
  }

 private:
  std::unique_ptr<Source> src_;
  uint64_t line_ = 0;
};

uint64_t load_le(const char* p, int bytes) {
  uint64_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = v << 8 | static_cast<uint8_t>(p[i]);
  return v;
}

void store_le(char* p, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) p[i] = static_cast<char>(v >> (8 * i));
}

class BinaryReader final : public TraceReader {
 public:
  explicit BinaryReader(std::unique_ptr<Source> source) : TraceReader(TraceFormat::binary), src_(std::move(source)) {
    const size_t have = src_->want(kBinaryHeaderBytes);
    const char* h = src_->data();
    if (have < kBinaryMagic.size() || !std::equal(kBinaryMagic.begin(), kBinaryMagic.end(), h))
      throw TraceError(src_->name() + ": byte offset 0: not a cachesim binary trace (no 'CSIMTRC' magic)");
    if (have < kBinaryHeaderBytes)
      throw TraceError(src_->name() + ": byte offset " + std::to_string(have) + ": header truncated (" +
                       std::to_string(have) + " of " + std::to_string(kBinaryHeaderBytes) + " bytes)");
    const uint64_t version = load_le(h + 8, 2), record = load_le(h + 10, 2), flags = load_le(h + 12, 4);
    if (version != kBinaryVersion)
      throw TraceError(src_->name() + ": byte offset 8: version " + std::to_string(version) + " is not supported (this reader reads version " +
                       std::to_string(kBinaryVersion) + ")");
    if (record != kBinaryRecordBytes)
      throw TraceError(src_->name() + ": byte offset 10: record size " + std::to_string(record) + " is not " + std::to_string(kBinaryRecordBytes));
    if (flags != 0) throw TraceError(src_->name() + ": byte offset 12: flags " + std::to_string(flags) + " are not 0");
    src_->consume(kBinaryHeaderBytes);
  }

  size_t read(std::span<Ref> out) override {
    size_t n = 0;
    while (n < out.size()) {
      const size_t have = src_->want(kBinaryRecordBytes);
      if (have == 0) break;
      if (have < kBinaryRecordBytes)
        throw TraceError(src_->name() + ": byte offset " + std::to_string(src_->offset()) + ": record truncated (" + std::to_string(have) +
                         " of " + std::to_string(kBinaryRecordBytes) + " bytes)");
      // Decode every whole record in the window.
      const size_t records = std::min(out.size() - n, src_->available() / kBinaryRecordBytes);
      const char* p = src_->data();
      for (size_t i = 0; i < records; ++i, p += kBinaryRecordBytes) {
        Ref& r = out[n + i];
        const uint64_t kind = static_cast<uint8_t>(p[10]);
        r.addr = load_le(p, 8);
        r.size = static_cast<uint32_t>(load_le(p + 8, 2));
        r.stream = static_cast<uint8_t>(p[11]);
        const uint64_t at = src_->offset() + i * kBinaryRecordBytes;
        if (kind >= kRefKinds)
          throw TraceError(src_->name() + ": byte offset " + std::to_string(at + 10) + ": record " + std::to_string(record_ + i) + ": kind " +
                           std::to_string(kind) + " is not one of 0..5");
        r.kind = static_cast<RefKind>(kind);
        if (r.size == 0 && is_demand(r.kind))
          throw TraceError(src_->name() + ": byte offset " + std::to_string(at + 8) + ": record " + std::to_string(record_ + i) +
                           ": size 0 for a demand access");
        if (std::string e = wraps(r.addr, r.size); !e.empty())
          throw TraceError(src_->name() + ": byte offset " + std::to_string(at) + ": record " + std::to_string(record_ + i) + ": " + e);
      }
      src_->consume(records * kBinaryRecordBytes);
      record_ += records;
      n += records;
    }
    return n;
  }

 private:
  std::unique_ptr<Source> src_;
  uint64_t record_ = 0;
};

std::unique_ptr<TraceReader> make_reader(std::unique_ptr<Source> src, TraceFormat format) {
  if (format == TraceFormat::binary) return std::make_unique<BinaryReader>(std::move(src));
  return std::make_unique<DinReader>(std::move(src), format);
}

bool starts_with_magic(Source& src) {
  return src.want(kBinaryMagic.size()) >= kBinaryMagic.size() && std::equal(kBinaryMagic.begin(), kBinaryMagic.end(), src.data());
}

}  // namespace

std::unique_ptr<TraceReader> TraceReader::open(const std::string& path) {
  auto src = open_source(path);
  const TraceFormat format = starts_with_magic(*src) ? TraceFormat::binary : TraceFormat::din;
  return make_reader(std::move(src), format);
}

std::unique_ptr<TraceReader> TraceReader::open(const std::string& path, TraceFormat format) {
  return make_reader(open_source(path), format);
}

std::unique_ptr<TraceReader> TraceReader::from_string(std::string text, TraceFormat format, std::string name) {
  return make_reader(std::make_unique<Source>(std::move(text), std::move(name)), format);
}

std::vector<Ref> read_all(TraceReader& reader) {
  std::vector<Ref> all;
  std::vector<Ref> batch(4096);
  while (const size_t n = reader.read(batch)) all.insert(all.end(), batch.begin(), batch.begin() + static_cast<ptrdiff_t>(n));
  return all;
}

TraceWriter::TraceWriter(const std::string& path, TraceFormat format) : path_(path), format_(format) {
  if (format == TraceFormat::dinero_din)
    throw TraceError(path + ": Dinero's strict din format cannot hold sizes; write din (label address size) instead");
  if (path == "-") {
    file_ = stdout;
  } else {
    temp_ = path + ".tmp." + std::to_string(::getpid());
    file_ = std::fopen(temp_.c_str(), "wb");
    if (file_ == nullptr) throw TraceError(temp_ + ": cannot create: " + std::strerror(errno));
  }
  if (format == TraceFormat::binary) {
    char header[kBinaryHeaderBytes] = {};
    std::copy(kBinaryMagic.begin(), kBinaryMagic.end(), header);
    store_le(header + 8, kBinaryVersion, 2);
    store_le(header + 10, kBinaryRecordBytes, 2);
    buffer_.assign(header, header + kBinaryHeaderBytes);
  }
}

TraceWriter::~TraceWriter() {
  if (file_ != nullptr && file_ != stdout) {
    std::fclose(file_);
    std::remove(temp_.c_str());
  }
}

void TraceWriter::write(std::span<const Ref> refs) {
  for (const Ref& r : refs) {
    const auto where = [&] { return path_ + ": record " + std::to_string(written_); };
    if (format_ == TraceFormat::binary) {
      if (r.size > 0xFFFF) throw TraceError(where() + ": size " + std::to_string(r.size) + " does not fit the binary format's 16 bits");
      char rec[kBinaryRecordBytes];
      store_le(rec, r.addr, 8);
      store_le(rec + 8, r.size, 2);
      rec[10] = static_cast<char>(r.kind);
      rec[11] = static_cast<char>(r.stream);
      buffer_.insert(buffer_.end(), rec, rec + kBinaryRecordBytes);
    } else {
      if (r.stream != 0)
        throw TraceError(where() + ": stream " + std::to_string(r.stream) + " cannot be written to a din trace (one file per stream instead)");
      const char label = format_ == TraceFormat::dinero_ext ? "rwimcv"[static_cast<int>(r.kind)] : static_cast<char>('0' + static_cast<int>(r.kind));
      char line[48];
      const int n = std::snprintf(line, sizeof line, "%c %llx %x\n", label, static_cast<unsigned long long>(r.addr), r.size);
      buffer_.insert(buffer_.end(), line, line + n);
    }
    ++written_;
    if (buffer_.size() >= kChunkBytes) {
      if (std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
        throw TraceError((temp_.empty() ? path_ : temp_) + ": write error: " + std::strerror(errno));
      buffer_.clear();
    }
  }
}

void TraceWriter::commit() {
  const std::string& target = temp_.empty() ? path_ : temp_;
  if (!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size())
    throw TraceError(target + ": write error: " + std::strerror(errno));
  buffer_.clear();
  if (std::fflush(file_) != 0) throw TraceError(target + ": write error: " + std::strerror(errno));
  if (file_ == stdout) return;
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (closed != 0) throw TraceError(target + ": write error: " + std::strerror(errno));
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temp_.c_str());
    throw TraceError(path_ + ": cannot rename " + temp_ + " over it: " + why);
  }
}

std::string_view name(TraceFormat f) {
  switch (f) {
    case TraceFormat::din: return "din";
    case TraceFormat::dinero_din: return "dinero-d";
    case TraceFormat::dinero_ext: return "dinero-D";
    case TraceFormat::binary: return "binary";
  }
  return "?";
}

}  // namespace cachesim
