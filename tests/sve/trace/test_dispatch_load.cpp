// The loaders fill every entry of the table from the real libraries: our
// build/lib pair and Debian's Mesa (skipped where Mesa is not installed).
// OES aliases and extension functions are not exported by every library, so
// the resolver falls back to eglGetProcAddress as an application would.
#include <dlfcn.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "sve/call.h"
#include "sve/dispatch.h"

namespace sve {
namespace {

struct Library {
  void* gles = nullptr;
  void* egl = nullptr;
  decltype(&::eglGetProcAddress) get_proc = nullptr;
  ~Library() {
    // Not closed: Mesa registers exit handlers that must find its code mapped.
  }
};

void* resolve(const char* name, void* ctx) {
  auto* lib = static_cast<Library*>(ctx);
  void* p = dlsym(std::string_view(name).starts_with("egl") ? lib->egl : lib->gles, name);
  if (!p && lib->get_proc) p = reinterpret_cast<void*>(lib->get_proc(name));
  return p;
}

bool open(Library& lib, const char* gles, const char* egl) {
  lib.gles = dlopen(gles, RTLD_NOW | RTLD_LOCAL);
  lib.egl = dlopen(egl, RTLD_NOW | RTLD_LOCAL);
  if (lib.egl) lib.get_proc = reinterpret_cast<decltype(&::eglGetProcAddress)>(dlsym(lib.egl, "eglGetProcAddress"));
  return lib.gles && lib.egl && lib.get_proc;
}

TEST(TraceDispatchLoad, OurLibrariesProvideEveryEntryPoint) {
  Library lib;
  ASSERT_TRUE(open(lib, SVE_OUR_GLES, SVE_OUR_EGL)) << dlerror();
  std::vector<std::string> missing;
  const GlesDispatch gl = load_gles(resolve, &lib, &missing);
  const EglDispatch egl = load_egl(resolve, &lib, &missing);
  EXPECT_TRUE(missing.empty()) << missing.size() << " missing, first " << missing.front();
  for (const CallInfo& c : all_calls()) {
    EXPECT_NE(c.egl ? dispatch_entry(egl, c.id) : dispatch_entry(gl, c.id), nullptr) << c.name;
  }
  // An alias resolves to its core function (the entry list says so).
  EXPECT_EQ(reinterpret_cast<void*>(gl.glAlphaFuncxOES), reinterpret_cast<void*>(gl.glAlphaFuncx));
}

TEST(TraceDispatchLoad, MesaProvidesEveryStandardEntryPoint) {
  if (!std::filesystem::exists(SVE_MESA_GLES) || !std::filesystem::exists(SVE_MESA_EGL)) {
    GTEST_SKIP() << "Mesa's libraries are not installed (" SVE_MESA_GLES ")";
  }
  Library lib;
  ASSERT_TRUE(open(lib, SVE_MESA_GLES, SVE_MESA_EGL)) << dlerror();
  std::vector<std::string> missing;
  const GlesDispatch gl = load_gles(resolve, &lib, &missing);
  load_egl(resolve, &lib, &missing);
  // Only our private extension is missing from Mesa.
  EXPECT_EQ(missing, std::vector<std::string>{"eglQueryFrameStatsEMDAVID"});
  // The core GLES 1.1 functions are exported by name.
  EXPECT_NE(dlsym(lib.gles, "glDrawElements"), nullptr);
  EXPECT_NE(gl.glDrawTexiOES, nullptr);
}

}  // namespace
}  // namespace sve
