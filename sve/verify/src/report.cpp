#include "sve/verify/report.h"

#include <cstdio>
#include <sstream>

namespace sve::verify {
namespace {

std::string fixed(const nlohmann::json& v, int decimals) {
  if (v.is_null()) return "inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v.get<double>());
  return buf;
}

std::string percent(const nlohmann::json& v) { return fixed(v.get<double>() * 100.0, 2) + "%"; }

std::string pixel(const nlohmann::json& p) {
  if (p.is_null()) return "none";
  auto rgba = [](const nlohmann::json& c) {
    return "(" + std::to_string(c[0].get<int>()) + ", " + std::to_string(c[1].get<int>()) + ", " +
           std::to_string(c[2].get<int>()) + ", " + std::to_string(c[3].get<int>()) + ")";
  };
  return "x " + std::to_string(p["x"].get<int>()) + ", GL y " + std::to_string(p["gl_y"].get<int>()) + " (image row " +
         std::to_string(p["y"].get<int>()) + "): test " + rgba(p["test"]) + ", reference " + rgba(p["reference"]);
}

}  // namespace

std::string render_markdown(const nlohmann::json& r) {
  std::ostringstream md;
  const nlohmann::json& tol = r["tolerance"];
  md << "# sve-verify: " << r["test_target"].get<std::string>() << " against " << r["reference_target"].get<std::string>()
     << "\n\n"
     << "- trace: `" << r["trace"].get<std::string>() << "`\n";
  if (!r["backend"].is_null()) md << "- EMDAVID_BACKEND: `" << r["backend"].get<std::string>() << "`\n";
  md << "- tolerance `" << tol["name"].get<std::string>() << "`: PSNR(RGBA) >= " << fixed(tol["min_psnr_db"], 1)
     << " dB and at most " << percent(tol["max_fraction"]) << " of the pixels off by more than "
     << tol["channel_threshold"].get<int>() << " LSB (" << tol["why"].get<std::string>() << ")\n"
     << "- verdict: frames " << (r["frames_ok"].get<bool>() ? "within tolerance" : "BEYOND tolerance") << ", counters "
     << (r["counters_ok"].get<bool>() ? "within their rules" : "BEYOND their rules") << "\n";
  for (const char* side : {"test", "reference"})
    if (!r["trace_error"][side].get<std::string>().empty())
      md << "- trace error (" << side << "): " << r["trace_error"][side].get<std::string>() << "\n";
  md << "\nPSNR in dB over 8-bit values (inf = identical); errors in 8-bit steps (LSB). Heat maps: colour ramp "
        "black (0), blue, red, yellow, white (= the scale in LSB); the EXR holds the float error per channel.\n\n"
     << "| frame | PSNR RGB | R | G | B | A | max | mean | > 1 LSB | > 2 LSB | verdict | counters | heat map (scale) |\n"
     << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---|---|\n";
  for (const nlohmann::json& f : r["frames"]) {
    const nlohmann::json& m = f["metrics"];
    md << "| " << f["index"].get<uint64_t>() << " | " << fixed(m["psnr_rgb"], 2) << " | " << fixed(m["psnr_r"], 1) << " | "
       << fixed(m["psnr_g"], 1) << " | " << fixed(m["psnr_b"], 1) << " | " << fixed(m["psnr_a"], 1) << " | "
       << m["max_abs"].get<int>() << " | " << fixed(m["mean_abs_rgb"], 3) << " | " << percent(m["frac_over_1"]) << " | "
       << percent(m["frac_over_2"]) << " | " << (f["within_tolerance"].get<bool>() ? "ok" : "**beyond**") << " | "
       << (f["counters"]["ok"].get<bool>() ? "ok" : "**beyond**") << " | ";
    if (f.contains("heatmap"))
      md << "[png](" << f["heatmap"]["png"].get<std::string>() << ") [exr](" << f["heatmap"]["exr"].get<std::string>()
         << ") (" << f["heatmap"]["scale_lsb"].get<int>() << ")";
    md << " |\n";
  }
  md << "\n## Counters (test - reference)\n\n| frame | counter | test | reference | difference | allowed | ok | rule |\n"
     << "|---:|---|---:|---:|---:|---:|---|---|\n";
  for (const nlohmann::json& f : r["frames"]) {
    for (const nlohmann::json& c : f["counters"]["checks"]) {
      // allowed is null for a counter that is reported, not judged.
      const bool judged = c.contains("allowed") && c.at("allowed").is_number();
      const std::string allowed = judged ? std::to_string(c.at("allowed").get<uint64_t>()) : std::string("-");
      const char* verdict = !judged ? "reported" : c.at("ok").get<bool>() ? "ok" : "**no**";
      md << "| " << f["index"].get<uint64_t>() << " | " << c["name"].get<std::string>() << " | " << c["test"].get<uint64_t>()
         << " | " << c["reference"].get<uint64_t>() << " | " << c["difference"].get<int64_t>() << " | " << allowed
         << " | " << verdict << " | " << c["rule"].get<std::string>() << " |\n";
    }
    if (!f["counters"]["missing"].empty()) {
      md << "| " << f["index"].get<uint64_t>() << " | not reported: ";
      for (const nlohmann::json& name : f["counters"]["missing"]) md << name.get<std::string>() << "; ";
      md << " | | | | | | |\n";
    }
  }
  for (const nlohmann::json& f : r["frames"]) {
    if (!f.contains("bisection")) continue;
    const nlohmann::json& b = f["bisection"];
    md << "\n## Frame " << f["index"].get<uint64_t>() << ": bisection over draws " << b["first_draw"].get<uint64_t>()
       << ".." << b["first_draw"].get<uint64_t>() + b["draw_count"].get<uint64_t>() << " (exclusive)\n\n"
       << "- result: " << b["result"].get<std::string>() << "\n";
    if (b.contains("probes")) {
      md << "- probes (draw: beyond tolerance?):";
      for (const auto& [draw, beyond] : b["probes"].items()) md << " " << draw << (beyond.get<bool>() ? " yes;" : " no;");
      md << "\n";
    }
    if (!b.contains("draw")) continue;
    md << "- draw " << b["draw"].get<uint64_t>() << " = trace call #" << b["call_index"].get<uint64_t>() << ": `"
       << b["call"].get<std::string>() << "`\n"
       << "- snapshot after it: PSNR RGB " << fixed(b["metrics"]["psnr_rgb"], 2) << " dB, max " << b["metrics"]["max_abs"].get<int>()
       << " LSB, " << percent(b["metrics"]["frac_over_threshold"]) << " of pixels beyond the threshold\n"
       << "- first pixel it made differ: " << pixel(b["first_pixel"]) << "\n";
    if (b.contains("heatmap"))
      md << "- heat map: [png](" << b["heatmap"]["png"].get<std::string>() << ") (scale " << b["heatmap"]["scale_lsb"].get<int>()
         << " LSB), [exr](" << b["heatmap"]["exr"].get<std::string>() << ")\n";
    if (!b["state"].get<std::string>().empty()) md << "\nGL state at that call:\n\n```\n" << b["state"].get<std::string>() << "\n```\n";
  }
  return md.str();
}

}  // namespace sve::verify
