# cachesim: trace-driven cache simulator (README.md). Filled in by issue 4.
