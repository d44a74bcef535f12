// Reports of a finished run: Dinero IV's text layout (per cache, the
// "Metrics / Total Instrn Data Read Write Misc" table) and JSON. One table
// of rows serves both, so the two cannot disagree.
#pragma once

#include <ostream>
#include <string>

#include "cachesim/system.h"
#include "options.h"

namespace cachesim::tool {

// Dinero's statistics block for one cache, under the heading `title`.
void print_cache_table(std::ostream& out, const std::string& title, const Stats& s);
// The whole text report: a Dinero IV run's layout (banner, summary of
// options, one table per cache) when options.dinero, else one table per
// cache headed by its name and configuration.
void print_text(std::ostream& out, const System& system, const RunOptions& options);
// The JSON report (docs/CACHESIM.md "JSON report").
std::string json_report(const System& system, const RunOptions& options);

}  // namespace cachesim::tool
