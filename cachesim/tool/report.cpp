// Text and JSON reports (report.h). The text table reproduces Dinero IV's
// layout, field widths included, so that `diff -b` against a Dinero run
// shows only real differences.
#include "report.h"

#include <array>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace cachesim::tool {

namespace {

// Dinero's columns: Total, Instrn, Data (= read + write + misc), Read, Write, Misc.
using Counts = std::array<uint64_t, 6>;
using Columns = std::array<double, 6>;

Counts columns(const std::array<uint64_t, kAccessTypes>& by_type) {
  const uint64_t r = by_type[static_cast<int>(AccessType::read)], w = by_type[static_cast<int>(AccessType::write)];
  const uint64_t i = by_type[static_cast<int>(AccessType::ifetch)], m = by_type[static_cast<int>(AccessType::misc)];
  return {r + w + i + m, i, r + w + m, r, w, m};
}

Columns as_double(const Counts& c) {
  Columns d{};
  for (size_t i = 0; i < c.size(); ++i) d[i] = static_cast<double>(c[i]);
  return d;
}



constexpr std::array<const char*, 6> kColumnKeys = {"total", "instrn", "data", "read", "write", "misc"};

// Dinero divides by max(x, 1) so that empty columns print 0.
double ratio(double a, double b) { return a / (b != 0 ? b : 1); }

std::string row(const char* label, const Columns& values, const char* number_format) {
  std::string s = label;
  char cell[64];
  for (const double v : values) {
    std::snprintf(cell, sizeof cell, number_format, v);
    s += '\t';
    s += cell;
  }
  return s + "\n";
}

std::string line(const char* label, double value, const char* number_format) {
  char cell[64];
  std::snprintf(cell, sizeof cell, number_format, value);
  return std::string(label) + cell + "\n";
}

Columns ratios(const Counts& a, const Counts& b) {
  Columns r{};
  for (size_t i = 0; i < a.size(); ++i) r[i] = ratio(static_cast<double>(a[i]), static_cast<double>(b[i]));
  return r;
}

template <class Cells>
nlohmann::json by_column(const Cells& c) {
  nlohmann::json j = nlohmann::json::object();
  for (size_t i = 0; i < c.size(); ++i) j[kColumnKeys[i]] = c[i];
  return j;
}

}  // namespace

void print_cache_table(std::ostream& out, const std::string& title, const Stats& s) {
  const Columns fetches = as_double(columns(s.fetches)), misses = as_double(columns(s.misses));
  Columns fraction{}, rate{};
  for (size_t i = 0; i < fetches.size(); ++i) {
    fraction[i] = ratio(fetches[i], fetches[0]);
    rate[i] = ratio(misses[i], fetches[i]);
  }
  const auto from = static_cast<double>(s.bytes_read), to = static_cast<double>(s.bytes_written);
  const double writes = fetches[4];
  std::string t = title + "\n";
  t += " Metrics\t\t      Total\t      Instrn\t       Data\t       Read\t      Write\t       Misc\n";
  t += " -----------------\t      ------\t      ------\t      ------\t      ------\t      ------\t      ------\n";
  t += row(" Demand Fetches\t", fetches, "%12.0f");
  t += row("  Fraction of total", fraction, "%12.4f");
  t += "\n";
  t += row(" Demand Misses\t", misses, "%12.0f");
  t += row("  Demand miss rate", rate, "%12.4f");
  t += "\n";
  t += line(" Multi-block refs      ", static_cast<double>(s.multiblock), "%12.0f");
  t += line(" Bytes From Memory\t", from, "%12.0f");
  t += line(" ( / Demand Fetches)\t", ratio(from, fetches[0]), "%12.4f");
  t += line(" Bytes To Memory\t", to, "%12.0f");
  t += line(" ( / Demand Writes)\t", ratio(to, writes), "%12.4f");
  t += line(" Total Bytes r/w Mem\t", from + to, "%12.0f");
  t += line(" ( / Demand Fetches)\t", ratio(from + to, fetches[0]), "%12.4f");
  t += "\n";
  out << t;
}

void print_text(std::ostream& out, const System& system, const RunOptions& options) {
  if (options.dinero) {
    out << "---cachesim, a trace-driven cache simulator with Dinero IV's command line\n"
           "---(counts follow Dinero IV's semantics; see docs/CACHESIM.md)\n\n"
           "---Summary of options (-help option gives usage information).\n\n";
    for (const std::string& s : options.dinero_summary) out << s << "\n";
    out << "\n---Simulation begins.\n---Simulation complete.\n";
    print_cache_table(out, system.spec(0).name, system.stats(0));
    out << "---Execution complete.\n";
    return;
  }
  for (size_t i = 0; i < system.size(); ++i)
    print_cache_table(out, system.spec(i).name + " (" + system.spec(i).config.describe() + ")", system.stats(i));
  out << "records " << system.records();
  if (system.unrouted() != 0) out << ", unrouted " << system.unrouted() << " (no cache took them)";
  out << "\n";
}

std::string json_report(const System& system, const RunOptions& options) {
  nlohmann::json j;
  j["tool"] = "cachesim";
  j["report_version"] = 1;
  j["records"] = system.records();
  j["unrouted"] = system.unrouted();
  j["inputs"] = nlohmann::json::array();
  for (const Input& in : options.inputs)
    j["inputs"].push_back({{"path", in.path}, {"cache", in.cache}});
  j["caches"] = nlohmann::json::array();
  for (size_t i = 0; i < system.size(); ++i) {
    const CacheSpec& spec = system.spec(i);
    const Config& c = spec.config;
    const Stats& s = system.stats(i);
    const Counts fetches = columns(s.fetches), misses = columns(s.misses);
    nlohmann::json ranges = nlohmann::json::array();
    for (const AddressRange& r : spec.ranges) ranges.push_back({{"begin", r.begin}, {"end", r.end}});
    j["caches"].push_back({
        {"name", spec.name},
        {"config",
         {{"size", c.size},
          {"line", c.line},
          {"assoc", c.ways()},
          {"sets", c.sets()},
          {"replacement", name(c.replacement)},
          {"seed", c.seed},
          {"write_back", c.write_back},
          {"write_allocate", name(c.write_allocate)},
          {"enabled", c.enabled},
          {"description", c.describe()}}},
        {"ranges", ranges},
        {"stream", spec.stream},
        {"fetches", by_column(fetches)},
        {"misses", by_column(misses)},
        {"miss_rate", by_column(ratios(misses, fetches))},
        {"multiblock", s.multiblock},
        {"bytes_from_memory", s.bytes_read},
        {"bytes_to_memory", s.bytes_written},
        {"writebacks", s.writebacks},
    });
  }
  return j.dump(2) + "\n";
}

}  // namespace cachesim::tool
