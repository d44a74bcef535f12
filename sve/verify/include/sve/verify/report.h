// The readable form of sve-verify's report.json (report.md): rendered from
// the JSON alone, so the two can never say different things.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace sve::verify {

std::string render_markdown(const nlohmann::json& report);

}  // namespace sve::verify
