// Parsers for the native cache specification and Dinero IV's command line.
// Dinero's flags are one table (kDineroFlags) that drives parsing, -help and
// the "Summary of options" block of the report, as Dinero's cmdargs.c does.
#include "options.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <functional>
#include <stdexcept>

namespace cachesim::tool {

namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument(why); }

uint64_t parse_number(std::string_view text, int base, std::string_view what) {
  if (base == 16 && text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) text.remove_prefix(2);
  uint64_t v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v, base);
  if (text.empty() || ec != std::errc{} || p != text.data() + text.size())
    fail(std::string(what) + " '" + std::string(text) + "' is not " + (base == 16 ? "a hexadecimal" : "an unsigned") + " number");
  return v;
}

Replacement parse_replacement(std::string_view v, std::string_view what) {
  if (v == "l" || v == "lru") return Replacement::lru;
  if (v == "f" || v == "fifo") return Replacement::fifo;
  if (v == "r" || v == "random") return Replacement::random;
  fail(std::string(what) + " '" + std::string(v) + "' is not one of l (LRU), f (FIFO), r (random)");
}

WriteAllocate parse_write_allocate(std::string_view v, std::string_view what) {
  if (v == "a" || v == "always") return WriteAllocate::always;
  if (v == "n" || v == "never") return WriteAllocate::never;
  if (v == "f" || v == "nofetch") return WriteAllocate::nofetch;
  fail(std::string(what) + " '" + std::string(v) + "' is not one of a (always), n (never), f (nofetch)");
}

// Dinero's -lN-Twback: a = always write back, n = never (write through),
// f = write back when no fetch is needed. Dinero IV tests f after the access
// has set the line's valid bits, so for a write that updates the cache it is
// always true: f behaves as a (docs/CACHESIM.md).
bool parse_write_back(std::string_view v, std::string_view what) {
  if (v == "a" || v == "f" || v == "back") return true;
  if (v == "n" || v == "through") return false;
  fail(std::string(what) + " '" + std::string(v) + "' is not one of a (write back), n (write through), f (nofetch)");
}

AddressRange parse_range(std::string_view v) {
  const size_t dash = v.find('-');
  if (dash == std::string_view::npos) fail("range '" + std::string(v) + "' is not LO-HI (hexadecimal, inclusive)");
  const uint64_t lo = parse_number(v.substr(0, dash), 16, "range start");
  const uint64_t hi = parse_number(v.substr(dash + 1), 16, "range end");
  if (hi < lo || hi == ~uint64_t{0}) fail("range '" + std::string(v) + "' ends before it starts");
  return {lo, hi + 1};
}

// The Dinero IV flags cachesim accepts. Each applies its argument to the
// options; `summary` renders the effective value as Dinero's summary does.
struct DineroFlag {
  std::string_view name;
  std::string_view arg;   // "" = no argument
  std::string_view help;
  std::function<void(RunOptions&, std::string_view)> apply;
  std::function<std::string(const RunOptions&)> summary;
};

Config& l1(RunOptions& o) { return o.caches.front().config; }
const Config& l1(const RunOptions& o) { return o.caches.front().config; }

const std::vector<DineroFlag>& dinero_flags() {
  static const std::vector<DineroFlag> flags = {
      {"-l1-usize", "P", "cache size in bytes (suffix k, m, g)",
       [](RunOptions& o, std::string_view v) { l1(o).size = parse_scaled(v, "-l1-usize"); },
       [](const RunOptions& o) { return std::to_string(l1(o).size); }},
      {"-l1-ubsize", "P", "block (line) size in bytes",
       [](RunOptions& o, std::string_view v) { l1(o).line = static_cast<uint32_t>(parse_scaled(v, "-l1-ubsize")); },
       [](const RunOptions& o) { return std::to_string(l1(o).line); }},
      {"-l1-usbsize", "P", "sub-block size; only equal to the block size is supported",
       [](RunOptions& o, std::string_view v) {
         if (parse_scaled(v, "-l1-usbsize") != l1(o).line)
           fail("-l1-usbsize " + std::string(v) + ": sub-blocks are not supported (give it after -l1-ubsize, equal to it)");
       },
       [](const RunOptions& o) { return std::to_string(l1(o).line); }},
      {"-l1-uassoc", "U", "associativity (ways per set)",
       [](RunOptions& o, std::string_view v) { l1(o).assoc = static_cast<uint32_t>(parse_number(v, 10, "-l1-uassoc")); },
       [](const RunOptions& o) { return std::to_string(l1(o).assoc); }},
      {"-l1-urepl", "C", "replacement: l LRU, f FIFO, r random",
       [](RunOptions& o, std::string_view v) { l1(o).replacement = parse_replacement(v, "-l1-urepl"); },
       [](const RunOptions& o) { return std::string(1, name(l1(o).replacement)[0]); }},
      {"-l1-ufetch", "C", "fetch policy: only d (demand) is supported",
       [](RunOptions&, std::string_view v) {
         if (v != "d") fail("-l1-ufetch " + std::string(v) + ": only demand fetch (d) is supported");
       },
       [](const RunOptions&) { return std::string("d"); }},
      {"-l1-uwalloc", "C", "write allocate: a always, n never, f nofetch",
       [](RunOptions& o, std::string_view v) { l1(o).write_allocate = parse_write_allocate(v, "-l1-uwalloc"); },
       [](const RunOptions& o) { return std::string(1, name(l1(o).write_allocate)[0]); }},
      {"-l1-uwback", "C", "write back: a always, n never (write through), f nofetch",
       [](RunOptions& o, std::string_view v) { l1(o).write_back = parse_write_back(v, "-l1-uwback"); },
       [](const RunOptions& o) { return std::string(l1(o).write_back ? "a" : "n"); }},
      {"-l1-useed", "U", "random replacement seed (cachesim's; Dinero has none)",
       [](RunOptions& o, std::string_view v) { l1(o).seed = parse_number(v, 10, "-l1-useed"); },
       [](const RunOptions& o) { return std::to_string(l1(o).seed); }},
      {"-skipcount", "U", "skip this many records at the start",
       [](RunOptions& o, std::string_view v) { o.skipcount = parse_scaled(v, "-skipcount"); },
       [](const RunOptions& o) { return std::to_string(o.skipcount); }},
      {"-flushcount", "U", "copy back and invalidate the cache every U records",
       [](RunOptions& o, std::string_view v) { o.flushcount = parse_scaled(v, "-flushcount"); },
       [](const RunOptions& o) { return std::to_string(o.flushcount); }},
      {"-maxcount", "U", "stop after U records",
       [](RunOptions& o, std::string_view v) { o.maxcount = parse_scaled(v, "-maxcount"); },
       [](const RunOptions& o) { return std::to_string(o.maxcount); }},
      {"-informat", "C", "input: D extended din (default), d traditional din, b cachesim binary",
       [](RunOptions& o, std::string_view v) {
         if (v == "d") o.format = TraceFormat::dinero_din;
         else if (v == "D") o.format = TraceFormat::dinero_ext;
         else if (v == "b") o.format = TraceFormat::binary;
         else fail("-informat " + std::string(v) + ": only d, D and b are supported (b is cachesim's binary format, not Dinero's)");
       },
       [](const RunOptions& o) {
         return std::string(o.format == TraceFormat::dinero_din ? "d" : o.format == TraceFormat::binary ? "b" : "D");
       }},
      {"-stat-idcombine", "", "combine instruction and data statistics (no effect: the cache is unified)",
       [](RunOptions&, std::string_view) {}, nullptr},
  };
  return flags;
}

}  // namespace

uint64_t parse_scaled(std::string_view text, std::string_view what) {
  int shift = 0;
  if (!text.empty()) {
    switch (text.back()) {
      case 'k': case 'K': shift = 10; break;
      case 'm': case 'M': shift = 20; break;
      case 'g': case 'G': shift = 30; break;
      default: break;
    }
  }
  const uint64_t v = parse_number(shift != 0 ? text.substr(0, text.size() - 1) : text, 10, what);
  if (shift != 0 && (v >> (64 - shift)) != 0) fail(std::string(what) + " '" + std::string(text) + "' is too large");
  return v << shift;
}

CacheSpec parse_cache_spec(std::string_view text) {
  CacheSpec spec;
  if (const size_t colon = text.find(':'); colon != std::string_view::npos) {
    spec.name = std::string(text.substr(0, colon));
    text.remove_prefix(colon + 1);
    if (spec.name.empty() || spec.name.find_first_of("=,") != std::string::npos)
      fail("cache name '" + spec.name + "' must be non-empty, without '=' or ','");
  }
  Config& c = spec.config;
  while (!text.empty()) {
    const size_t comma = text.find(',');
    const std::string_view item = text.substr(0, comma);
    text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    const size_t eq = item.find('=');
    const std::string_view key = item.substr(0, eq);
    const std::string_view value = eq == std::string_view::npos ? std::string_view{} : item.substr(eq + 1);
    const std::string where = "cache '" + spec.name + "': " + std::string(key);
    const auto need_value = [&] {
      if (eq == std::string_view::npos) fail(where + " needs a value (" + std::string(key) + "=...)");
    };
    if (key == "size") {
      need_value();
      c.size = parse_scaled(value, where);
    } else if (key == "line") {
      need_value();
      c.line = static_cast<uint32_t>(parse_scaled(value, where));
    } else if (key == "assoc") {
      need_value();
      c.assoc = value == "full" ? 0 : static_cast<uint32_t>(parse_number(value, 10, where));
    } else if (key == "repl") {
      need_value();
      c.replacement = parse_replacement(value, where);
    } else if (key == "seed") {
      need_value();
      c.seed = parse_number(value, 10, where);
    } else if (key == "write") {
      need_value();
      if (value != "back" && value != "through") fail(where + " '" + std::string(value) + "' is not back or through");
      c.write_back = value == "back";
    } else if (key == "alloc") {
      need_value();
      c.write_allocate = parse_write_allocate(value, where);
    } else if (key == "range") {
      need_value();
      spec.ranges.push_back(parse_range(value));
    } else if (key == "stream") {
      need_value();
      const uint64_t s = parse_number(value, 10, where);
      if (s < 1 || s > 255) fail(where + " " + std::to_string(s) + " is outside 1..255");
      spec.stream = static_cast<uint8_t>(s);
    } else if (key == "off" && eq == std::string_view::npos) {
      c.enabled = false;
    } else {
      fail("cache '" + spec.name + "': unknown key '" + std::string(key) +
           "' (size, line, assoc, repl, seed, write, alloc, range, stream, off)");
    }
  }
  if (const std::string why = c.check(); !why.empty()) fail("cache '" + spec.name + "': " + why);
  return spec;
}

Input parse_input(std::string_view text, const std::vector<CacheSpec>& caches) {
  if (const size_t eq = text.find('='); eq != std::string_view::npos) {
    const std::string_view name = text.substr(0, eq);
    for (const CacheSpec& s : caches)
      if (s.name == name) return {std::string(text.substr(eq + 1)), s.name};
  }
  return {std::string(text), ""};
}

bool is_dinero_command_line(std::span<const std::string> args) {
  return std::any_of(args.begin(), args.end(), [](const std::string& a) {
    return a.rfind("-l1-", 0) == 0 || a.rfind("-l2-", 0) == 0 || a == "-informat" || a == "-maxcount" || a == "-skipcount";
  });
}

RunOptions parse_dinero_command_line(std::span<const std::string> args) {
  RunOptions o;
  o.dinero = true;
  o.caches.push_back({"l1-ucache", {}, {}, 0});
  o.format = TraceFormat::dinero_ext;  // Dinero IV's default input format
  bool size_given = false, line_given = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    const auto& flags = dinero_flags();
    const auto f = std::find_if(flags.begin(), flags.end(), [&](const DineroFlag& d) { return d.name == a; });
    if (f == flags.end()) {
      if (a.rfind("-l", 0) == 0)
        fail("Dinero flag '" + a + "' is not supported: cachesim's Dinero mode simulates one level-1 unified cache (-l1-u*)");
      fail("Dinero flag '" + a + "' is not recognised (cachesim -help lists the supported ones)");
    }
    std::string_view value;
    if (!f->arg.empty()) {
      if (i + 1 >= args.size()) fail("Dinero flag '" + a + "' needs an argument (" + std::string(f->arg) + ")");
      value = args[++i];
    }
    f->apply(o, value);
    size_given |= f->name == "-l1-usize";
    line_given |= f->name == "-l1-ubsize";
  }
  if (!size_given || !line_given) fail("a Dinero command line needs -l1-usize and -l1-ubsize");
  if (const std::string why = l1(o).check(); !why.empty()) fail("l1-ucache: " + why);
  for (const DineroFlag& f : dinero_flags())
    if (f.summary) o.dinero_summary.push_back(std::string(f.name) + " " + f.summary(o));
  o.inputs.push_back({"-", ""});
  return o;
}

std::string dinero_help() {
  std::string s;
  for (const DineroFlag& f : dinero_flags()) {
    std::string left = "  " + std::string(f.name) + (f.arg.empty() ? "" : " " + std::string(f.arg));
    left.resize(std::max<size_t>(left.size() + 1, 24), ' ');
    s += left + std::string(f.help) + "\n";
  }
  return s;
}

}  // namespace cachesim::tool
