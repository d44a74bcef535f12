#include "gl_ext.h"

#include <EGL/egl.h>

#include <cstring>

namespace conform {

ExtFunctions ext;

void load_ext_functions() {
#define CONFORM_EXT_LOAD(type, name) ext.name = reinterpret_cast<type>(eglGetProcAddress(#name));
  CONFORM_EXT_FUNCTIONS(CONFORM_EXT_LOAD)
#undef CONFORM_EXT_LOAD
}

bool has_extension(const char* name) {
  const char* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!list) return false;
  const size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name)) {
    const bool starts = p == list || p[-1] == ' ';
    const bool ends = p[n] == '\0' || p[n] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

}  // namespace conform
