// The NOR chip: geometry checks, erase/program semantics, the power-cut
// budget, and the backing file. The slot layout on top lives in flash_layout.cpp.
#include "host_emu/flash.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace host_emu {

namespace {

constexpr uint32_t kMinSectorBytes = 4u << 10;
constexpr uint32_t kMaxSectorBytes = 1u << 20;
constexpr uint32_t kMinSectors = 3;  // the slot table and one sector per slot
constexpr uint32_t kMaxSectors = 4096;

bool is_pow2(uint32_t v) { return v != 0 && (v & (v - 1)) == 0; }

// Does [offset, offset + n) lie on the chip? (64-bit sum: no wrap-around.)
bool on_chip(uint32_t offset, uint32_t n, uint32_t chip_bytes) {
  return static_cast<uint64_t>(offset) + n <= chip_bytes;
}

std::string errno_text() { return std::strerror(errno); }

// Bytes written until the first failure (all n on success); *err is its
// errno, or 0 when pwrite took no bytes without saying why.
size_t write_all(int fd, const uint8_t* p, size_t n, off_t at, int* err) {
  size_t done = 0;
  while (done < n) {
    const ssize_t w = ::pwrite(fd, p + done, n - done, at + static_cast<off_t>(done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      *err = w < 0 ? errno : 0;
      break;
    }
    done += static_cast<size_t>(w);
  }
  return done;
}

}  // namespace

const char* to_string(FlashError e) {
  switch (e) {
    case FlashError::none: return "none";
    case FlashError::out_of_range: return "out of range";
    case FlashError::misaligned: return "not on sector boundaries";
    case FlashError::not_erased: return "not erased (a program may only clear bits)";
    case FlashError::verify_failed: return "image does not verify";
    case FlashError::io: return "backing file error";
    case FlashError::write_protected: return "write-protected";
    case FlashError::power_lost: return "power lost";
  }
  return "?";
}

std::string check(const FlashParams& p) {
  if (!is_pow2(p.sector_bytes) || p.sector_bytes < kMinSectorBytes || p.sector_bytes > kMaxSectorBytes)
    return "flash sector_bytes " + std::to_string(p.sector_bytes) + " must be a power of two in 4 KiB .. 1 MiB";
  if (p.sector_count < kMinSectors || p.sector_count > kMaxSectors)
    return "flash sector_count " + std::to_string(p.sector_count) + " must be in 3 .. 4096";
  if (static_cast<uint64_t>(p.sector_bytes) * p.sector_count > 0x80000000ull)
    return "flash of " + std::to_string(p.sector_count) + " x " + std::to_string(p.sector_bytes) +
           " bytes exceeds 2 GiB";
  return {};
}

Flash::Flash(const FlashParams& params) : params_(params) {
  if (const std::string why = check(params); !why.empty()) throw std::invalid_argument(why);
  array_.assign(bytes(), 0xFF);
}

Flash Flash::formatted(const FlashParams& params) {
  Flash f(params);
  format(f);  // cannot fail on an erased chip with its budget untouched
  return f;
}

Flash Flash::with_contents(const FlashParams& params, std::vector<uint8_t> contents) {
  Flash f(params);
  if (contents.size() != f.bytes())
    throw std::invalid_argument("flash contents of " + std::to_string(contents.size()) + " bytes, chip has " +
                                std::to_string(f.bytes()));
  f.array_ = std::move(contents);
  return f;
}

Flash Flash::open_file(const std::string& path, const FlashParams& params) {
  Flash f(params);
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno != ENOENT) throw std::runtime_error("flash file " + path + ": " + errno_text());
    // A new chip leaves the factory formatted; it reaches the disk whole or not at all.
    f = formatted(params);
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) throw std::runtime_error("flash file " + tmp + ": " + errno_text());
    int err = 0;
    bool ok = write_all(fd, f.array_.data(), f.array_.size(), 0, &err) == f.array_.size();
    if (ok && ::fsync(fd) != 0) {
      ok = false;
      err = errno;
    }
    const std::string why = err ? std::strerror(err) : "the file took no more bytes";
    ::close(fd);
    if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
      ::unlink(tmp.c_str());
      throw std::runtime_error("flash file " + path + ": cannot create: " + (ok ? errno_text() : why));
    }
  }
  f.path_ = path;
  f.fd_ = ::open(path.c_str(), O_RDWR);
  if (f.fd_ < 0) throw std::runtime_error("flash file " + path + ": " + errno_text());
  if (::fstat(f.fd_, &st) != 0 || static_cast<uint64_t>(st.st_size) != f.bytes())
    throw std::runtime_error("flash file " + path + ": " + std::to_string(st.st_size) + " bytes, the chip (" +
                             std::to_string(params.sector_count) + " sectors of " +
                             std::to_string(params.sector_bytes) + " bytes) needs " + std::to_string(f.bytes()));
  size_t got = 0;
  while (got < f.array_.size()) {
    const ssize_t r = ::pread(f.fd_, f.array_.data() + got, f.array_.size() - got, static_cast<off_t>(got));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) throw std::runtime_error("flash file " + path + ": read failed at byte " + std::to_string(got));
    got += static_cast<size_t>(r);
  }
  if (const std::string why = check_format(f); !why.empty())
    throw std::runtime_error("flash file " + path + ": " + why);
  return f;
}

Flash::Flash(Flash&& o) noexcept
    : params_(o.params_),
      path_(std::move(o.path_)),
      array_(std::move(o.array_)),
      budget_(o.budget_),
      fd_(std::exchange(o.fd_, -1)) {}

Flash& Flash::operator=(Flash&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    params_ = o.params_;
    path_ = std::move(o.path_);
    array_ = std::move(o.array_);
    budget_ = o.budget_;
    fd_ = std::exchange(o.fd_, -1);
  }
  return *this;
}

Flash::~Flash() {
  if (fd_ >= 0) ::close(fd_);
}

FlashResult Flash::read(uint32_t offset, void* dst, uint32_t n) const {
  if (!on_chip(offset, n, bytes())) return {FlashError::out_of_range, offset};
  std::memcpy(dst, array_.data() + offset, n);
  return {};
}

uint32_t Flash::spend(uint32_t n) {
  if (budget_.operations == 0 || budget_.bytes == 0) return 0;
  --budget_.operations;
  const uint32_t done = budget_.bytes < n ? static_cast<uint32_t>(budget_.bytes) : n;
  budget_.bytes -= done;
  if (done < n) budget_.operations = 0;  // the supply is gone for good
  return done;
}

FlashResult Flash::erase(uint32_t offset, uint32_t n) {
  if (!on_chip(offset, n, bytes())) return {FlashError::out_of_range, offset};
  if (offset % params_.sector_bytes != 0) return {FlashError::misaligned, offset};
  if (n % params_.sector_bytes != 0) return {FlashError::misaligned, offset + n};
  // One operation per sector, as a NOR chip's sector-erase command.
  for (uint32_t s = offset; s < offset + n; s += params_.sector_bytes) {
    const uint32_t done = spend(params_.sector_bytes);
    if (const FlashResult r = persist(s, nullptr, done); !r.ok()) return r;
    std::memset(array_.data() + s, 0xFF, done);
    if (done < params_.sector_bytes) return {FlashError::power_lost, s + done};
  }
  return {};
}

FlashResult Flash::program(uint32_t offset, const void* src, uint32_t n) {
  if (!on_chip(offset, n, bytes())) return {FlashError::out_of_range, offset};
  const auto* in = static_cast<const uint8_t*>(src);
  uint8_t* cell = array_.data() + offset;
  for (uint32_t i = 0; i < n; ++i)
    if ((cell[i] & in[i]) != in[i]) return {FlashError::not_erased, offset + i};
  const uint32_t done = spend(n);
  if (const FlashResult r = persist(offset, in, done); !r.ok()) return r;
  std::memcpy(cell, in, done);
  if (done < n) return {FlashError::power_lost, offset + done};
  return {};
}

FlashResult Flash::persist(uint32_t offset, const uint8_t* src, uint32_t n) {
  if (fd_ < 0) return {};
  static const std::vector<uint8_t> erased(kMaxSectorBytes, 0xFF);  // an erase writes at most one sector
  int err = 0;
  const size_t done = write_all(fd_, src ? src : erased.data(), n, offset, &err);
  if (done < n) return {FlashError::io, offset + static_cast<uint32_t>(done), err};
  return {};
}

}  // namespace host_emu
