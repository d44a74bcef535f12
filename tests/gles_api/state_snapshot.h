// Every value the application can query from the current context, as
// floats in a fixed order: each query-table row, each enable cap, every
// parameter of the eight lights and of the material. Two snapshots are equal
// exactly when no query can tell the states apart.
#pragma once

#include <GLES/gl.h>

#include <vector>

#include "query.h"

inline std::vector<float> query_snapshot() {
  std::vector<float> all;
  const gles::QueryRows q = gles::query_rows();
  for (size_t r = 0; r < q.count; ++r) {
    float v[gles::kMaxQueryValues];
    glGetFloatv(q.rows[r].pname, v);
    all.insert(all.end(), v, v + q.rows[r].count);
  }
  const gles::CapRows caps = gles::cap_rows();
  for (size_t i = 0; i < caps.count; ++i) all.push_back(glIsEnabled(caps.rows[i].cap));
  const GLenum light_pnames[] = {GL_AMBIENT,       GL_DIFFUSE,     GL_SPECULAR,
                                 GL_POSITION,      GL_SPOT_DIRECTION, GL_SPOT_EXPONENT,
                                 GL_SPOT_CUTOFF,   GL_CONSTANT_ATTENUATION, GL_LINEAR_ATTENUATION,
                                 GL_QUADRATIC_ATTENUATION};
  for (GLenum light = GL_LIGHT0; light < GL_LIGHT0 + 8; ++light)
    for (GLenum p : light_pnames) {
      float v[4] = {};
      glGetLightfv(light, p, v);
      all.insert(all.end(), v, v + 4);
    }
  for (GLenum p : {GL_AMBIENT, GL_DIFFUSE, GL_SPECULAR, GL_EMISSION, GL_SHININESS}) {
    float v[4] = {};
    glGetMaterialfv(GL_FRONT, p, v);
    all.insert(all.end(), v, v + 4);
  }
  return all;
}
