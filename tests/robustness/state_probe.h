// "State unchanged on error", checked generically: at the start of a test
// the probe asks the context which of the headers' enums it answers as a
// glGetFloatv / glGetIntegerv pname, a glIsEnabled cap, a light, material,
// texture-environment and texture-parameter query; a snapshot is then every
// answer, and two snapshots differ exactly where some state changed. New
// queries others add are picked up without editing this file.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "entry_points.h"
#include "gl_enums.h"

namespace robust {

class StateProbe {
 public:
  static constexpr int kMaxValues = 64;  // the longest answer (compressed formats, matrices)

  struct Snapshot {
    std::vector<float> values;
  };

  // Asks the current context which queries it answers. Leaves no GL error.
  void discover() {
    queries_.clear();
    entries_.clear();
    add("glGetFloatv", [](GLenum p, float* v) { glGetFloatv(p, v); });
    add("glGetIntegerv", [](GLenum p, float* v) {
      GLint i[kMaxValues];
      std::memset(i, 0x5A, sizeof i);
      glGetIntegerv(p, i);
      for (int k = 0; k < kMaxValues; ++k) v[k] = static_cast<float>(i[k]);
    });
    add("glIsEnabled", [](GLenum p, float* v) { v[0] = glIsEnabled(p); });
    for (GLenum light = GL_LIGHT0; light <= GL_LIGHT7; ++light)
      if (exists(glGetLightfv)) add("glGetLightfv", [light](GLenum p, float* v) { glGetLightfv(light, p, v); });
    if (exists(glGetMaterialfv)) {
      add("glGetMaterialfv(FRONT)", [](GLenum p, float* v) { glGetMaterialfv(GL_FRONT, p, v); });
      add("glGetMaterialfv(BACK)", [](GLenum p, float* v) { glGetMaterialfv(GL_BACK, p, v); });
    }
    if (exists(glGetTexEnvfv) && exists(glActiveTexture))
      for (GLenum unit : {GL_TEXTURE0, GL_TEXTURE1})
        add("glGetTexEnvfv", [unit](GLenum p, float* v) {
          GLint active = GL_TEXTURE0;
          glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
          glActiveTexture(unit);
          glGetTexEnvfv(GL_TEXTURE_ENV, p, v);
          glActiveTexture(static_cast<GLenum>(active));
        });
    if (exists(glGetTexParameterfv))
      add("glGetTexParameterfv", [](GLenum p, float* v) { glGetTexParameterfv(GL_TEXTURE_2D, p, v); });
    glGetError();
  }

  Snapshot take() const {
    Snapshot s;
    s.values.reserve(entries_.size() * kMaxValues);
    float v[kMaxValues];
    for (const Entry& e : entries_) {
      std::memset(v, 0x5A, sizeof v);
      queries_[e.query].get(e.pname, v);
      s.values.insert(s.values.end(), v, v + kMaxValues);
    }
    return s;
  }

  // Empty when equal, else the first query that answers differently.
  std::string diff(const Snapshot& a, const Snapshot& b) const {
    for (size_t i = 0; i < entries_.size(); ++i) {
      if (std::memcmp(&a.values[i * kMaxValues], &b.values[i * kMaxValues], kMaxValues * sizeof(float)) == 0)
        continue;
      char buf[96];
      std::snprintf(buf, sizeof buf, "%s(0x%04X): %g -> %g", queries_[entries_[i].query].name, entries_[i].pname,
                    a.values[i * kMaxValues], b.values[i * kMaxValues]);
      return buf;
    }
    return {};
  }

  size_t size() const { return entries_.size(); }

 private:
  struct Query {
    const char* name;
    std::function<void(GLenum, float*)> get;
  };
  struct Entry {
    size_t query;
    GLenum pname;
  };

  void add(const char* name, std::function<void(GLenum, float*)> get) {
    glGetError();
    float v[kMaxValues];
    for (GLenum e : kHeaderEnums) {
      get(e, v);
      if (glGetError() == GL_NO_ERROR) entries_.push_back({queries_.size(), e});
    }
    queries_.push_back({name, std::move(get)});
  }

  std::vector<Query> queries_;
  std::vector<Entry> entries_;
};

}  // namespace robust
