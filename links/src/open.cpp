// Back-end selection from EMDAVID_BACKEND-style specs. One option table
// drives parsing, range checks and the error text, so adding a model
// parameter means adding one row.
#include "links/open.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <new>

#include "host_emu/board.h"
#include "hw_regs/board_regs.h"
#include "links/inproc_link.h"

namespace links {
namespace {

const struct Row {
  const char* name;
  uint64_t lo, hi;
  bool size_suffix;  // accepts K, M, G
  void (*set)(host_emu::BoardParams&, uint32_t);
  const char* doc;
} kOptions[] = {
    {"gmem", 4096, hw::board::map::kGmemMaxBytes, true,
     [](host_emu::BoardParams& p, uint32_t v) { p.gmem_bytes = v; }, "graphics memory, bytes, multiple of 4K"},
    {"subpixel", 0, 8, false, [](host_emu::BoardParams& p, uint32_t v) { p.emdavid.formats.subpixel_bits = v; },
     "x/y fraction bits"},
    {"color", 0, 16, false, [](host_emu::BoardParams& p, uint32_t v) { p.emdavid.formats.color_frac_bits = v; },
     "colour fraction bits"},
    {"tex", 8, 24, false,
     [](host_emu::BoardParams& p, uint32_t v) { p.emdavid.formats.texcoord_frac_bits = v; },
     "texture-coordinate fraction bits"},
    {"z", 16, 32, false, [](host_emu::BoardParams& p, uint32_t v) { p.emdavid.formats.z_bits = v; },
     "depth bits"},
    {"generic_spans", 0, 1, false,
     [](host_emu::BoardParams& p, uint32_t v) { p.emdavid.specialised_spans = v == 0; },
     "1 runs the generic span routine, to measure the specialisation gain"},
};

void say(char* err, uint32_t bytes, const char* fmt, const char* a, const char* b = "") {
  if (bytes) std::snprintf(err, bytes, fmt, a, b);
}

// Parses "name=value" of length len into p; false with the reason in err.
bool apply(const char* opt, size_t len, host_emu::BoardParams& p, char* err, uint32_t err_bytes) {
  char text[64];
  if (len == 0 || len >= sizeof text) {
    say(err, err_bytes, "EMDAVID_BACKEND: empty or overlong option '%.40s'", opt);
    return false;
  }
  std::memcpy(text, opt, len);
  text[len] = '\0';
  char* eq = std::strchr(text, '=');
  if (!eq) {
    say(err, err_bytes, "EMDAVID_BACKEND: option '%s' has no '=value'", text);
    return false;
  }
  *eq = '\0';
  const char* value = eq + 1;
  for (const Row& r : kOptions) {
    if (std::strcmp(text, r.name) != 0) continue;
    char* end = nullptr;
    uint64_t v = std::strtoull(value, &end, 10);
    if (end == value || value[0] == '-') {
      say(err, err_bytes, "EMDAVID_BACKEND: %s=%s is not a number", r.name, value);
      return false;
    }
    if (r.size_suffix && *end) {
      const int shift = *end == 'K' ? 10 : *end == 'M' ? 20 : *end == 'G' ? 30 : -1;
      if (shift > 0) {
        // Saturate instead of wrapping, so the range check below names it.
        v = v > (UINT64_MAX >> shift) ? UINT64_MAX : v << shift;
        ++end;
      }
    }
    if (*end) {
      say(err, err_bytes, "EMDAVID_BACKEND: %s=%s has trailing characters", r.name, value);
      return false;
    }
    if (v < r.lo || v > r.hi || (r.size_suffix && v % 4096)) {
      if (err_bytes)
        std::snprintf(err, err_bytes, "EMDAVID_BACKEND: %s=%s outside %llu..%llu%s (%s)", r.name, value,
                      static_cast<unsigned long long>(r.lo), static_cast<unsigned long long>(r.hi),
                      r.size_suffix ? ", multiple of 4096" : "", r.doc);
      return false;
    }
    r.set(p, static_cast<uint32_t>(v));
    return true;
  }
  char names[96] = "";
  for (const Row& r : kOptions) {
    std::strncat(names, " ", sizeof names - std::strlen(names) - 1);
    std::strncat(names, r.name, sizeof names - std::strlen(names) - 1);
  }
  say(err, err_bytes, "EMDAVID_BACKEND: unknown option '%s' (known:%s)", text, names);
  return false;
}

}  // namespace

ddi::Status parse_backend_spec(const char* spec, host_emu::BoardParams* params, char* err, uint32_t err_bytes) {
  if (err_bytes) err[0] = '\0';
  if (!spec || !*spec) spec = "inproc";
  const size_t kind_len = std::strcspn(spec, ":");
  if ((kind_len == 6 && std::strncmp(spec, "socket", 6) == 0) ||
      (kind_len == 3 && std::strncmp(spec, "usb", 3) == 0)) {
    say(err, err_bytes, "EMDAVID_BACKEND=%s: not built yet: the board process and USB link arrive with issue 5",
        spec);
    return ddi::Status::unsupported;
  }
  if (kind_len != 6 || std::strncmp(spec, "inproc", 6) != 0) {
    say(err, err_bytes, "EMDAVID_BACKEND=%s: unknown back end (inproc, socket:..., usb:...)", spec);
    return ddi::Status::invalid_argument;
  }
  host_emu::BoardParams p;
  if (spec[kind_len] == ':') {
    const char* opt = spec + kind_len + 1;
    for (;;) {
      const size_t len = std::strcspn(opt, ",");
      if (!apply(opt, len, p, err, err_bytes)) return ddi::Status::invalid_argument;
      if (opt[len] == '\0') break;
      opt += len + 1;
    }
  }
  if (const std::string why = host_emu::check(p); !why.empty()) {
    say(err, err_bytes, "EMDAVID_BACKEND=%s: %s", spec, why.c_str());
    return ddi::Status::invalid_argument;
  }
  *params = p;
  return ddi::Status::ok;
}

ddi::Link* open_link(const char* spec, char* err, uint32_t err_bytes) {
  host_emu::BoardParams params;
  if (parse_backend_spec(spec, &params, err, err_bytes) != ddi::Status::ok) return nullptr;
  ddi::Link* link = new (std::nothrow) InprocLink(params);
  if (!link) say(err, err_bytes, "EMDAVID_BACKEND=%s: out of host memory for the in-process board", spec ? spec : "");
  return link;
}

void close_link(ddi::Link* link) { delete link; }

}  // namespace links
