// conform-compare: judges our stack against Mesa from the two runs' outputs.
//
//   conform-compare images --mesa DIR --ours DIR --known-failures FILE --failures-dir DIR
//     For every scene of DIR/manifest.tsv: both frames exist, our run drew
//     through the API (not the CPU reference) with our renderer, the GL
//     errors agree, and the frames agree within the scene's tolerance. A
//     failing scene leaves <scene>.ours.png, .mesa.png and .diff.png in the
//     failures dir and prints its figures.
//   conform-compare api --mesa FILE --ours FILE --implementation-dependent FILE --known-failures FILE
//     Every case line (`case<TAB>answer`) must be equal, except the cases the
//     implementation-dependent list names (only present on both).
//
// Known failures are `name  # reason` lines. Exit status 1 on an unexpected
// failure and on an unexpected pass (a fixed case must leave the list, so
// the list stays honest), 2 on bad input.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "png_io.h"

namespace {

using conform::Image;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The lines of a text file; false (with a message) when it cannot be read.
bool read_lines(const std::string& path, std::vector<std::string>* lines) {
  std::ifstream in(path);
  if (!in) {
    std::fprintf(stderr, "conform-compare: cannot read %s\n", path.c_str());
    return false;
  }
  for (std::string line; std::getline(in, line);) lines->push_back(line);
  return true;
}

// A line of a checked-in list: `name [ours=ANSWER]  # reason`.
struct ListEntry {
  std::string reason;
  std::string pin;  // implementation-dependent cases only: our required answer, if any
};
using NameList = std::map<std::string, ListEntry>;

// Blank lines and lines starting with # are skipped; every entry needs a reason.
bool read_name_list(const std::string& path, NameList* out) {
  std::vector<std::string> lines;
  if (!read_lines(path, &lines)) return false;
  for (std::string line : lines) {
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    const auto hash = line.find('#');
    const std::string head = trim(line.substr(0, hash));
    const auto space = head.find_first_of(" \t");
    const std::string name = head.substr(0, space);
    const std::string rest = space == std::string::npos ? "" : trim(head.substr(space));
    ListEntry e;
    e.reason = hash == std::string::npos ? "" : trim(line.substr(hash + 1));
    if (rest.rfind("ours=", 0) == 0) e.pin = rest.substr(5);
    if (e.reason.empty() || (!rest.empty() && e.pin.empty())) {
      std::fprintf(stderr, "conform-compare: %s: bad entry '%s' (want: name [ours=ANSWER]  # reason)\n",
                   path.c_str(), line.c_str());
      return false;
    }
    (*out)[name] = e;
  }
  return true;
}

// A scene's result line, `key=value ...`; renderer= runs to the end of the
// line (the name has spaces). Empty when the scene left no result.
std::map<std::string, std::string> read_result(const std::string& path) {
  std::map<std::string, std::string> kv;
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return kv;
  const auto r = line.find("renderer=");
  if (r != std::string::npos) {
    kv["renderer"] = trim(line.substr(r + 9));
    line.resize(r);
  }
  std::stringstream ss(line);
  for (std::string tok; ss >> tok;) {
    const auto eq = tok.find('=');
    if (eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
  }
  return kv;
}

struct ManifestRow {
  std::string name, config, tolerance;
  double min_psnr = 0;
  int threshold = 0;
  double max_fraction = 0;
  std::string extension, reference;
};

bool read_manifest(const std::string& path, std::vector<ManifestRow>* rows) {
  std::vector<std::string> lines;
  if (!read_lines(path, &lines)) return false;
  for (const std::string& line : lines) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '\t');) f.push_back(c);
    if (f.size() < 9) return false;
    rows->push_back({f[0], f[1], f[2], std::strtod(f[3].c_str(), nullptr), std::atoi(f[4].c_str()),
                     std::strtod(f[5].c_str(), nullptr), f[6], f[7]});
  }
  return true;
}

struct Figures {
  double psnr_db = INFINITY;
  double fraction = 0;  // of pixels with a channel off by more than the threshold
  int max_diff = 0;
};

Figures measure(const Image& a, const Image& b, int threshold) {
  Figures f;
  double sq = 0;
  size_t off = 0;
  const size_t pixels = a.rgba.size() / 4;
  for (size_t p = 0; p < pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      sq += double(d) * d;
      worst = std::max(worst, d);
    }
    f.max_diff = std::max(f.max_diff, worst);
    off += worst > threshold;
  }
  const double mse = sq / double(a.rgba.size());
  f.psnr_db = mse == 0 ? INFINITY : 10.0 * std::log10(255.0 * 255.0 / mse);
  f.fraction = double(off) / double(pixels);
  return f;
}

// |ours - mesa| x 4 per channel, with the pixels beyond the threshold
// marked in full magenta so that sparse edge differences stand out.
Image diff_image(const Image& a, const Image& b, int threshold) {
  Image d = a;
  for (size_t p = 0; p < a.rgba.size() / 4; ++p) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      const int v = std::abs(int(a.rgba[p * 4 + c]) - int(b.rgba[p * 4 + c]));
      worst = std::max(worst, v);
      d.rgba[p * 4 + c] = static_cast<uint8_t>(std::min(255, v * 4));
    }
    worst = std::max(worst, std::abs(int(a.rgba[p * 4 + 3]) - int(b.rgba[p * 4 + 3])));
    if (worst > threshold) {
      d.rgba[p * 4 + 0] = 255;
      d.rgba[p * 4 + 1] = 0;
      d.rgba[p * 4 + 2] = 255;
    }
    d.rgba[p * 4 + 3] = 255;
  }
  return d;
}

std::string fmt_psnr(double v) {
  char b[32];
  if (std::isinf(v))
    std::snprintf(b, sizeof b, "inf");
  else
    std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

// One scene: empty string when it passes, else why it does not.
std::string judge_scene(const ManifestRow& m, const std::string& mesa_dir, const std::string& ours_dir,
                        const std::string& failures_dir, std::string* figures) {
  const auto mr = read_result(mesa_dir + "/" + m.name + ".txt");
  const auto orr = read_result(ours_dir + "/" + m.name + ".txt");
  auto status = [](const std::map<std::string, std::string>& r) {
    if (r.empty()) return std::string("no result (renderer did not run the scene)");
    std::string s;
    for (const auto& [k, v] : r) s += k + "=" + v + " ";
    return s;
  };
  if (mr.count("status") == 0 || mr.at("status") != "ok") return "Mesa run failed: " + status(mr);
  if (orr.count("status") == 0 || orr.at("status") != "ok") return "our run failed: " + status(orr);
  if (orr.at("path") != "api") return "our stack does not list " + m.extension + " (drew the CPU reference)";
  if (orr.count("renderer") && mr.count("renderer") && orr.at("renderer") == mr.at("renderer"))
    return "the 'ours' run loaded Mesa (" + orr.at("renderer") + "): check LD_LIBRARY_PATH";
  if (orr.at("gl_error") != mr.at("gl_error"))
    return "GL error after drawing: ours " + orr.at("gl_error") + ", Mesa " + mr.at("gl_error");
  Image mesa, ours;
  if (!conform::read_png(mesa_dir + "/" + m.name + ".png", &mesa)) return "Mesa frame missing";
  if (!conform::read_png(ours_dir + "/" + m.name + ".png", &ours)) return "our frame missing";
  if (mesa.width != ours.width || mesa.height != ours.height) return "frame sizes differ";
  const Figures f = measure(ours, mesa, m.threshold);
  char b[200];
  std::snprintf(b, sizeof b, "psnr=%s dB (>= %s) off=%.4f (<= %g, >%d) max_diff=%d", fmt_psnr(f.psnr_db).c_str(),
                fmt_psnr(m.min_psnr).c_str(), f.fraction, m.max_fraction, m.threshold, f.max_diff);
  *figures = b;
  const bool ok = f.psnr_db >= m.min_psnr && f.fraction <= m.max_fraction;
  if (ok) return {};
  const std::string base = failures_dir + "/" + m.name;
  conform::write_png(base + ".ours.png", ours);
  conform::write_png(base + ".mesa.png", mesa);
  conform::write_png(base + ".diff.png", diff_image(ours, mesa, m.threshold));
  return "outside tolerance '" + m.tolerance + "' (images in " + base + ".{ours,mesa,diff}.png)";
}

// Shared by both modes: prints the verdict per case and the summary.
struct Tally {
  int passed = 0, expected_fail = 0, unexpected_fail = 0, unexpected_pass = 0;

  void record(const std::string& name, const std::string& why, const std::string& figures,
              const NameList& known) {
    const bool listed = known.count(name) != 0;
    if (why.empty() && !listed) {
      ++passed;
      std::printf("PASS  %-34s %s\n", name.c_str(), figures.c_str());
    } else if (why.empty()) {
      ++unexpected_pass;
      std::printf("XPASS %-34s %s -- passes now: remove it from the known failures\n", name.c_str(),
                  figures.c_str());
    } else if (listed) {
      ++expected_fail;
      std::printf("XFAIL %-34s %s %s [known: %s]\n", name.c_str(), why.c_str(), figures.c_str(),
                  known.at(name).reason.c_str());
    } else {
      ++unexpected_fail;
      std::printf("FAIL  %-34s %s %s\n", name.c_str(), why.c_str(), figures.c_str());
    }
  }

  int finish(const char* what) const {
    std::printf("%s: %d pass, %d known failures, %d unexpected failures, %d unexpected passes\n", what, passed,
                expected_fail, unexpected_fail, unexpected_pass);
    return unexpected_fail || unexpected_pass ? 1 : 0;
  }
};

// Known-failure names that name nothing are stale too.
bool check_listed_exist(const NameList& known, const std::set<std::string>& names,
                        const char* list) {
  bool ok = true;
  for (const auto& [name, reason] : known)
    if (!names.count(name)) {
      std::printf("STALE %s names '%s', which is not a case\n", list, name.c_str());
      ok = false;
    }
  return ok;
}

int compare_images(const std::map<std::string, std::string>& opt) {
  std::vector<ManifestRow> rows;
  NameList known;
  if (!read_manifest(opt.at("--mesa") + "/manifest.tsv", &rows) ||
      !read_name_list(opt.at("--known-failures"), &known))
    return 2;
  Tally t;
  std::set<std::string> names;
  for (const ManifestRow& m : rows) {
    names.insert(m.name);
    std::string figures;
    const std::string why = judge_scene(m, opt.at("--mesa"), opt.at("--ours"), opt.at("--failures-dir"), &figures);
    t.record(m.name, why, figures, known);
  }
  const bool fresh = check_listed_exist(known, names, "known_failures_scenes.txt");
  return t.finish("conformance images") | (fresh ? 0 : 1);
}

bool read_cases(const std::string& path, std::vector<std::pair<std::string, std::string>>* out) {
  std::vector<std::string> lines;
  if (!read_lines(path, &lines)) return false;
  for (const std::string& line : lines) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    out->emplace_back(line.substr(0, tab), line.substr(tab + 1));
  }
  return true;
}

// The GL error a case's answer ends with (" err=0x...."), or "" if none.
std::string error_of(const std::string& answer) {
  const auto at = answer.rfind(" err=");
  return at == std::string::npos ? std::string() : answer.substr(at);
}

int compare_api(const std::map<std::string, std::string>& opt) {
  std::vector<std::pair<std::string, std::string>> mesa, ours;
  NameList known, dependent;
  if (!read_cases(opt.at("--mesa"), &mesa) || !read_cases(opt.at("--ours"), &ours) ||
      !read_name_list(opt.at("--known-failures"), &known) ||
      !read_name_list(opt.at("--implementation-dependent"), &dependent))
    return 2;
  if (mesa.empty()) {
    std::fprintf(stderr, "conform-compare: the Mesa run answered no case\n");
    return 2;
  }
  const std::map<std::string, std::string> ours_by_name(ours.begin(), ours.end());
  Tally t;
  std::set<std::string> names;
  for (const auto& [name, answer] : mesa) {
    names.insert(name);
    const auto it = ours_by_name.find(name);
    std::string why;
    if (it == ours_by_name.end())
      why = "no answer from our stack (its group crashed?)";
    else if (!dependent.count(name) && it->second != answer)
      why = "ours '" + it->second + "' vs Mesa '" + answer + "'";
    else if (dependent.count(name) && !dependent.at(name).pin.empty() && it->second != dependent.at(name).pin)
      why = "ours '" + it->second + "', expected '" + dependent.at(name).pin + "'";
    else if (dependent.count(name) && dependent.at(name).pin.empty() && error_of(it->second) != error_of(answer))
      why = "the value may differ, the GL error may not: ours '" + it->second + "' vs Mesa '" + answer + "'";
    t.record(name, why, {}, known);
  }
  const bool fresh = check_listed_exist(known, names, "known_failures_api.txt") &&
                     check_listed_exist(dependent, names, "implementation_dependent.txt");
  return t.finish("conformance api") | (fresh ? 0 : 1);
}

int usage() {
  std::fprintf(stderr,
               "usage: conform-compare images --mesa DIR --ours DIR --known-failures FILE --failures-dir DIR\n"
               "       conform-compare api --mesa FILE --ours FILE --implementation-dependent FILE "
               "--known-failures FILE\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string mode = argv[1];
  std::map<std::string, std::string> opt;
  for (int i = 2; i + 1 < argc; i += 2) opt[argv[i]] = argv[i + 1];
  auto has = [&](std::initializer_list<const char*> keys) {
    return std::all_of(keys.begin(), keys.end(), [&](const char* k) { return opt.count(k) != 0; });
  };
  if (mode == "images" && has({"--mesa", "--ours", "--known-failures", "--failures-dir"}))
    return compare_images(opt);
  if (mode == "api" && has({"--mesa", "--ours", "--implementation-dependent", "--known-failures"}))
    return compare_api(opt);
  return usage();
}
