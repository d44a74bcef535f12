// The scenes section of emdavid-bench (see emdavid_bench.cpp).
#pragma once

#include <cstdint>

#include <nlohmann/json.hpp>

// Each demo scene at width x height, `runs` runs of `frames` timed frames,
// with specialised and with generic span routines.
nlohmann::json bench_scenes(uint32_t width, uint32_t height, int frames, int runs);
