// conform-scenes: renders the conformance scenes through whatever
// libGLESv1_CM.so.1 / libEGL.so.1 the dynamic linker finds (Mesa by default,
// ours with LD_LIBRARY_PATH) and writes DIR/<scene>.png, DIR/<scene>.txt (how
// it was drawn, the GL error after drawing) and DIR/manifest.tsv (the scene
// table with tolerances, for conform-compare and the docs generator).
//
// Each scene gets a fresh display and context, so no state leaks from one
// to the next; scenes render in a child process that is restarted after a
// crash, so a crash or a missing entry point fails one scene (render_all).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "gl_ext.h"
#include "scene.h"

namespace conform {
namespace {

std::string g_fail_reason;

std::vector<Scene> all_scenes() {
  std::vector<Scene> all;
  for (auto table : {transform_scenes(), raster_scenes(), lighting_scenes(), array_scenes(), texture_scenes(),
                     texenv_scenes(), fragment_scenes(), extension_scenes()})
    all.insert(all.end(), table.begin(), table.end());
  return all;
}

bool read_rgba(const Frame& f, Image* img) {
  img->width = f.width;
  img->height = f.height;
  img->rgba.assign(static_cast<size_t>(f.width * f.height * 4), 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadPixels(0, 0, f.width, f.height, GL_RGBA, GL_UNSIGNED_BYTE, img->rgba.data());
  return glGetError() == GL_NO_ERROR;
}

void flip_rows(Image* img) {
  const size_t row = static_cast<size_t>(img->width) * 4;
  for (int y = 0; y < img->height / 2; ++y)
    std::swap_ranges(img->rgba.begin() + static_cast<long>(row * static_cast<size_t>(y)),
                     img->rgba.begin() + static_cast<long>(row * static_cast<size_t>(y + 1)),
                     img->rgba.begin() + static_cast<long>(row * static_cast<size_t>(img->height - 1 - y)));
}

bool write_text(const std::string& path, const std::string& text) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fputs(text.c_str(), f);
  return std::fclose(f) == 0;
}

// Draws, reads back and writes the PNG; the result line on success, else
// the reason.
std::string draw_and_write(const Scene& s, const Frame& f, const std::string& base) {
  load_ext_functions();
  // llvmpipe does not dither (gallium has no dither state); every scene but
  // the dither ones compares with dithering off so RGB565 frames can agree.
  glDisable(GL_DITHER);
  const bool use_reference = s.extension && !has_extension(s.extension);
  if (use_reference && !s.reference) return std::string("status=missing_extension extension=") + s.extension;
  (use_reference ? s.reference : s.draw)(f);
  glFinish();
  const GLenum draw_error = glGetError();
  if (!g_fail_reason.empty()) return "status=scene_failed reason=" + g_fail_reason;
  Image img;
  if (!(s.read ? s.read : read_rgba)(f, &img)) return "status=read_failed";
  flip_rows(&img);
  if (!write_png(base + ".png", img)) return "status=png_failed";
  // The renderer names the library that drew, so a run meant for ours that
  // loaded Mesa (a wrong LD_LIBRARY_PATH) cannot pass as ours.
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  char line[320];
  std::snprintf(line, sizeof line, "status=ok path=%s gl_error=0x%04x renderer=%s",
                use_reference ? "reference" : "api", draw_error, renderer ? renderer : "?");
  return line;
}

void render_one(const Scene& s, const Frame& f, const std::string& out) {
  const std::string base = out + "/" + s.name;
  g_fail_reason.clear();
  EglSession session;
  const std::string result = open_session(s.config, f.width, f.height, &session)
                                 ? draw_and_write(s, f, base)
                                 : std::string("status=no_session config=") + config_name(s.config);
  close_session(&session);
  write_text(base + ".txt", result + "\n");
}

bool has_result(const std::string& out, const Scene& s) {
  FILE* f = std::fopen((out + "/" + s.name + ".txt").c_str(), "r");
  if (f) std::fclose(f);
  return f != nullptr;
}

// Renders `run` in order in a child process, each scene on a fresh display
// and context. Loading a GL stack costs more than most scenes (llvmpipe's
// LLVM alone is ~0.1 s of relocations), so one child renders many; when it
// dies (a crash, or the dynamic linker's exit 127 on a missing entry
// point), the scene it was on gets the status and a new child carries on
// with the next, so one failure costs one scene.
void render_all(const std::vector<const Scene*>& run, const Frame& f, const std::string& out, bool fork_each) {
  for (const Scene* s : run) {
    std::remove((out + "/" + s->name + ".png").c_str());  // never compare a stale frame
    std::remove((out + "/" + s->name + ".txt").c_str());
  }
  size_t next = 0;
  while (next < run.size()) {
    if (!fork_each) {
      render_one(*run[next++], f, out);
      continue;
    }
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
      for (size_t i = next; i < run.size(); ++i) render_one(*run[i], f, out);
      _exit(0);
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    while (next < run.size() && has_result(out, *run[next])) ++next;
    if (next == run.size()) break;
    char line[96];
    if (WIFSIGNALED(status))
      std::snprintf(line, sizeof line, "status=crashed signal=%d\n", WTERMSIG(status));
    else if (WEXITSTATUS(status) == 127)  // ld.so's "symbol lookup error", named on stderr
      std::snprintf(line, sizeof line, "status=exited code=127 reason=unresolved_entry_point\n");
    else
      std::snprintf(line, sizeof line, "status=exited code=%d\n", WEXITSTATUS(status));
    write_text(out + "/" + run[next]->name + ".txt", line);
    ++next;
  }
}

std::string manifest(const std::vector<Scene>& scenes) {
  std::string m = "# scene\tconfig\ttolerance\tmin_psnr_db\tchannel_threshold\tmax_fraction\textension\treference\tfeatures\n";
  for (const Scene& s : scenes) {
    char line[512];
    std::snprintf(line, sizeof line, "%s\t%s\t%s\t%g\t%d\t%g\t%s\t%s\t%s\n", s.name, config_name(s.config),
                  s.tolerance->name, s.tolerance->min_psnr_db, s.tolerance->channel_threshold,
                  s.tolerance->max_fraction, s.extension ? s.extension : "-", s.reference ? "cpu" : "-",
                  s.features);
    m += line;
  }
  return m;
}

int usage() {
  std::fprintf(stderr,
               "usage: conform-scenes (--scene NAME ... | --all) --out DIR [--size WxH] [--no-fork]\n"
               "       conform-scenes --list      (the scene table as TSV on stdout)\n"
               "       conform-scenes --tolerances (each tolerance with its justification)\n");
  return 2;
}

}  // namespace

void scene_fail(const char* why) {
  if (g_fail_reason.empty()) g_fail_reason = why;
}

}  // namespace conform

int main(int argc, char** argv) {
  using namespace conform;
  const std::vector<Scene> scenes = all_scenes();
  std::vector<std::string> wanted;
  std::string out;
  Frame frame{64, 64};
  bool all = false, fork_each = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--all") {
      all = true;
    } else if (a == "--no-fork") {
      fork_each = false;
    } else if (a == "--list") {
      std::fputs(manifest(scenes).c_str(), stdout);
      return 0;
    } else if (a == "--tolerances") {
      for (const Tolerance* t : all_tolerances())
        std::printf("%s\tpsnr>=%g dB, <= %g of pixels off by > %d: %s\n", t->name, t->min_psnr_db,
                    t->max_fraction, t->channel_threshold, t->why);
      return 0;
    } else if (a == "--scene" && i + 1 < argc) {
      wanted.push_back(argv[++i]);
    } else if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else if (a == "--size" && i + 1 < argc) {
      if (std::sscanf(argv[++i], "%dx%d", &frame.width, &frame.height) != 2 || frame.width < 16 ||
          frame.height < 16 || frame.width > 512 || frame.height > 512) {
        std::fprintf(stderr, "conform-scenes: --size wants WxH with sides in 16..512\n");
        return 2;
      }
    } else {
      return usage();
    }
  }
  if (out.empty() || (all == !wanted.empty())) return usage();
  mkdir(out.c_str(), 0755);  // an existing directory is fine; write_text reports the rest
  if (!write_text(out + "/manifest.tsv", manifest(scenes))) {
    std::fprintf(stderr, "conform-scenes: cannot write into %s\n", out.c_str());
    return 2;
  }
  std::vector<const Scene*> run;
  for (const Scene& s : scenes) {
    bool selected = all;
    for (const auto& w : wanted) selected = selected || w == s.name;
    if (selected) run.push_back(&s);
  }
  if (run.empty()) {
    std::fprintf(stderr, "conform-scenes: no such scene\n");
    return 2;
  }
  render_all(run, frame, out, fork_each);
  int rendered = 0;
  for (const Scene* s : run) {
    Image img;
    if (read_png(out + "/" + s->name + ".png", &img))
      ++rendered;
    else
      std::fprintf(stderr, "conform-scenes: %s did not render (see %s/%s.txt)\n", s->name, out.c_str(), s->name);
  }
  std::printf("conform-scenes: %d of %zu scenes rendered into %s\n", rendered, run.size(), out.c_str());
  // Scenes that did not render are reported by conform-compare against the
  // known-failures list; the run itself succeeded.
  return 0;
}
