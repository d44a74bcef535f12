// Which board a "usb:" spec means: its own options (one table: name, range,
// doc line, setter; the RemoteLink options go to parse_remote_option) and the
// choice among the attached boards. No libusb here, so builds without the
// USB link still parse and explain usb: specs.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "links/usb.h"

namespace links::usb {

const char* to_string(UsbResult r) {
  switch (r) {
    case UsbResult::ok: return "ok";
    case UsbResult::timeout: return "timeout";
    case UsbResult::stall: return "endpoint stalled";
    case UsbResult::no_device: return "no device";
    case UsbResult::io: return "I/O error";
    case UsbResult::access: return "no permission";
    case UsbResult::busy: return "busy";
    case UsbResult::not_found: return "not found";
    case UsbResult::overflow: return "overflow";
    case UsbResult::other: return "other error";
  }
  return "?";
}

void format_port_path(const UsbBoardId& id, char* out, uint32_t bytes) {
  if (!bytes) return;
  int n = std::snprintf(out, bytes, "%u-", id.bus);
  if (id.port_depth == 0) n += std::snprintf(out + n, n < static_cast<int>(bytes) ? bytes - n : 0, "0");
  for (int i = 0; i < id.port_depth && n < static_cast<int>(bytes); ++i)
    n += std::snprintf(out + n, bytes - n, i ? ".%u" : "%u", id.ports[i]);
}

namespace {

// The USB IDs, hex with or without 0x as lsusb prints them.
const struct Option {
  const char* name;
  void (*set)(UsbSpec&, uint16_t);
  const char* doc;
} kOptions[] = {
    {"vid", [](UsbSpec& s, uint16_t v) { s.vid = v; }, "USB vendor ID"},
    {"pid", [](UsbSpec& s, uint16_t v) { s.pid = v; }, "USB product ID"},
};

bool apply(const char* opt, size_t len, UsbSpec& spec, char* err, uint32_t err_bytes) {
  char text[128];
  if (len == 0 || len >= sizeof text) {
    if (err_bytes) std::snprintf(err, err_bytes, "usb: empty or overlong option '%.40s'", opt);
    return false;
  }
  std::memcpy(text, opt, len);
  text[len] = '\0';
  char* eq = std::strchr(text, '=');
  if (!eq) {
    if (err_bytes) std::snprintf(err, err_bytes, "usb: option '%s' has no '=value'", text);
    return false;
  }
  *eq = '\0';
  const char* value = eq + 1;
  if (std::strcmp(text, "serial") == 0) {
    if (!*value || std::strlen(value) >= sizeof spec.serial) {
      if (err_bytes)
        std::snprintf(err, err_bytes, "usb: serial=%s must be 1..%zu characters (the board's iSerialNumber)", value,
                      sizeof spec.serial - 1);
      return false;
    }
    std::strcpy(spec.serial, value);
    return true;
  }
  for (const Option& o : kOptions) {
    if (std::strcmp(text, o.name) != 0) continue;
    char* end = nullptr;
    const uint64_t v = std::strtoull(value, &end, 16);
    if (end == value || *end || value[0] == '-' || v > 0xFFFF) {
      if (err_bytes)
        std::snprintf(err, err_bytes, "usb: %s=%s is not a hex number in 0x0000..0xffff (%s)", o.name, value, o.doc);
      return false;
    }
    o.set(spec, static_cast<uint16_t>(v));
    return true;
  }
  char why[160];
  switch (parse_remote_option(text, value, &spec.remote, why, sizeof why)) {
    case OptionResult::handled: return true;
    case OptionResult::bad:
      // The shared option parser does not know which spec it serves.
      if (err_bytes) std::snprintf(err, err_bytes, "usb: %s", why);
      return false;
    case OptionResult::not_mine: break;
  }
  if (err_bytes)
    std::snprintf(err, err_bytes, "usb: unknown option '%s' (known: vid=0x..., pid=0x..., serial=..., %s)", text,
                  remote_options_help());
  return false;
}

}  // namespace

ddi::Status parse_usb_spec(const char* options, UsbSpec* spec, char* err, uint32_t err_bytes) {
  if (err_bytes) err[0] = '\0';
  UsbSpec s;
  if (options && *options) {
    for (const char* opt = options;;) {
      const size_t len = std::strcspn(opt, ",");
      if (!apply(opt, len, s, err, err_bytes)) return ddi::Status::invalid_argument;
      if (opt[len] == '\0') break;
      opt += len + 1;
    }
  }
  *spec = s;
  return ddi::Status::ok;
}

int select_board(const UsbBoardId* boards, int count, const UsbSpec& spec, char* err, uint32_t err_bytes) {
  if (count <= 0) {
    if (err_bytes)
      std::snprintf(err, err_bytes, "no emDavid board attached (looked for VID:PID %04x:%04x)", spec.vid, spec.pid);
    return -1;
  }
  int chosen = -1, matches = 0;
  for (int i = 0; i < count; ++i) {
    if (spec.serial[0] && std::strcmp(boards[i].serial, spec.serial) != 0) continue;
    if (chosen < 0) chosen = i;
    ++matches;
  }
  if (matches == 1) return chosen;
  // Name the boards there so the user can pick one.
  char seen[160] = "";
  for (int i = 0; i < count; ++i) {
    char path[32], one[96];
    format_port_path(boards[i], path, sizeof path);
    std::snprintf(one, sizeof one, "%s%s serial '%s'", i ? ", " : "", path,
                  boards[i].serial[0] ? boards[i].serial : "(none)");
    std::strncat(seen, one, sizeof seen - std::strlen(seen) - 1);
  }
  if (err_bytes) {
    if (matches == 0)
      std::snprintf(err, err_bytes, "no emDavid board with serial '%s' (VID:PID %04x:%04x); attached: %s", spec.serial,
                    spec.vid, spec.pid, seen);
    else
      std::snprintf(err, err_bytes, "%d emDavid boards match%s%s (VID:PID %04x:%04x): %s; pick one with usb:serial=...",
                    matches, spec.serial[0] ? " serial " : "", spec.serial, spec.vid, spec.pid, seen);
  }
  return -1;
}

}  // namespace links::usb
