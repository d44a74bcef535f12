// Runs the inputs of a RunOptions through its caches: routing by input
// binding, the Dinero counters (-skipcount, -maxcount, -flushcount) over the
// records of all inputs in order, and the final copy-back.
#pragma once

#include <ostream>

#include "cachesim/system.h"
#include "options.h"

namespace cachesim::tool {

// Throws TraceError for an unreadable input, std::invalid_argument for a bad
// configuration or an input bound to an unknown cache. Prints a progress
// line to `progress` (if not null) every 2^25 records.
System run(const RunOptions& options, std::ostream* progress);

}  // namespace cachesim::tool
