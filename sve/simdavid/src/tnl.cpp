// Transform and lighting of one vertex, by the GLES 1.1 spec's equations in
// double (sections 2.10-2.12, 3.3): position to eye and clip space, normal by
// the inverse transpose with rescale/normalize, the lighting equation for
// both faces, texture matrices, fog coordinate and point size attenuation.
// prepare_tnl derives the per-draw constants once.
#include <algorithm>
#include <cmath>

#include "context.h"
#include "front.h"

namespace simdavid {

namespace {

bool is_identity(const Mat4& m) { return m == Mat4{}; }

// Normals transform by the inverse transpose of the upper-left 3x3 (GL
// 2.11.3): the cofactor matrix / det, row-major, n' = N n (0 when singular).
std::array<double, 9> normal_matrix(const Mat4& m) {
  const double a = m(0, 0), b = m(0, 1), cc = m(0, 2), d = m(1, 0), e = m(1, 1), f = m(1, 2), g = m(2, 0),
               h = m(2, 1), i = m(2, 2);
  const double c00 = e * i - f * h, c01 = f * g - d * i, c02 = d * h - e * g;
  const double c10 = cc * h - b * i, c11 = a * i - cc * g, c12 = b * g - a * h;
  const double c20 = b * f - cc * e, c21 = cc * d - a * f, c22 = a * e - b * d;
  const double det = a * c00 + b * c01 + cc * c02;
  const double id = det != 0 ? 1 / det : 0;
  return {c00 * id, c01 * id, c02 * id, c10 * id, c11 * id, c12 * id, c20 * id, c21 * id, c22 * id};
}

std::array<double, 3> times(const std::array<double, 9>& N, const std::array<double, 3>& n0) {
  return {N[0] * n0[0] + N[1] * n0[1] + N[2] * n0[2], N[3] * n0[0] + N[4] * n0[1] + N[5] * n0[2],
          N[6] * n0[0] + N[7] * n0[1] + N[8] * n0[2]};
}

// GL 2.12.1: the colour one face receives from every enabled light. `n` is
// the unit eye normal already flipped for the back face; `ambient_diffuse`
// replaces the material's when colour material is on.
Vec4 light_face(const Context& c, const TnlSetup& s, const Material& m, const Vec4& ad, const Vec4& eye,
                const std::array<double, 3>& n) {
  const LightingState& L = c.lighting;
  const Vec4& acm = s.color_material ? ad : m.ambient;
  const Vec4& dcm = s.color_material ? ad : m.diffuse;
  double r[3];
  for (int k = 0; k < 3; ++k) r[k] = m.emission[k] + acm[k] * L.model_ambient[k];
  // The vertex as a point: eye / w (w is 1 unless the application gave another).
  const double iw = eye[3] != 0 ? 1 / eye[3] : 0;
  const double V[3] = {eye[0] * iw, eye[1] * iw, eye[2] * iw};
  for (int li = 0; li < s.light_count; ++li) {
    const Light& l = L.light[s.lights[li]];
    const TnlSetup::LightSetup& sp = s.light_setup[li];
    const bool positional = l.position[3] != 0;
    double vp[3];
    double att = 1;
    if (positional) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        vp[k] = sp.position[k] - V[k];
        d2 += vp[k] * vp[k];
      }
      const double d = std::sqrt(d2);
      att = 1 / (l.constant_attenuation + l.linear_attenuation * d + l.quadratic_attenuation * d2);
      if (d > 0)
        for (double& x : vp) x /= d;
    } else {
      for (int k = 0; k < 3; ++k) vp[k] = sp.vp[k];
    }
    double spot = 1;
    if (l.spot_cutoff != 180) {
      // Unit vector from the light to the vertex against the spot direction.
      const double* sd = l.spot_direction.data();
      const double cosang = sp.direction_length > 0 ? -dot3(vp, sd) / sp.direction_length : 0;
      spot = cosang >= sp.cos_cutoff ? std::pow(std::max(cosang, 0.0), l.spot_exponent) : 0;
    }
    const double k = att * spot;
    if (k == 0) continue;
    const double ndotvp = std::max(dot3(n.data(), vp), 0.0);
    double spec = 0;
    if (ndotvp > 0) {
      // Half vector with the viewer at infinity (ES 1.1 has no local viewer).
      const double local[3] = {vp[0], vp[1], vp[2] + 1};
      const double* h = positional ? local : sp.half.data();
      const double hl = positional ? std::sqrt(dot3(h, h)) : sp.half_length;
      const double ndoth = hl > 0 ? std::max(dot3(n.data(), h) / hl, 0.0) : 0;
      spec = m.shininess == 0 ? 1 : (ndoth > 0 ? std::pow(ndoth, m.shininess) : 0);
    }
    for (int j = 0; j < 3; ++j)
      r[j] += k * (acm[j] * l.ambient[j] + ndotvp * dcm[j] * l.diffuse[j] + spec * m.specular[j] * l.specular[j]);
  }
  return {clamp01(r[0]), clamp01(r[1]), clamp01(r[2]), clamp01(dcm[3])};
}

}  // namespace

TnlSetup prepare_tnl(const Context& c) {
  TnlSetup s;
  const TransformState& t = c.transform;
  s.modelview = t.modelview.top();
  s.mvp = t.projection.top() * s.modelview;
  s.lighting = c.lighting.enabled;
  s.two_side = c.lighting.two_side;
  s.color_material = c.lighting.color_material;
  for (int i = 0; i < kMaxLights; ++i)
    if (c.lighting.light_enabled[i]) {
      const Light& l = c.lighting.light[i];
      const double* sd = l.spot_direction.data();
      TnlSetup::LightSetup& ls = s.light_setup[s.light_count];
      ls.direction_length = std::sqrt(dot3(sd, sd));
      ls.cos_cutoff = std::cos(l.spot_cutoff * (M_PI / 180));
      if (l.position[3] != 0) {
        const double pw = 1 / l.position[3];
        for (int k = 0; k < 3; ++k) ls.position[k] = l.position[k] * pw;
      } else {
        for (int k = 0; k < 3; ++k) ls.vp[k] = l.position[k];
        const double d = std::sqrt(dot3(ls.vp.data(), ls.vp.data()));
        if (d > 0)
          for (double& x : ls.vp) x /= d;
        ls.half = {ls.vp[0], ls.vp[1], ls.vp[2] + 1};
        ls.half_length = std::sqrt(dot3(ls.half.data(), ls.half.data()));
      }
      s.lights[s.light_count++] = i;
    }
  s.normal_matrix = normal_matrix(s.modelview);
  if (t.rescale_normal && !t.normalize) {
    // GL 2.11.3: f = 1 / sqrt(m31^2 + m32^2 + m33^2) of the inverse's third row,
    // which is the third column of the inverse transpose.
    const auto& n = s.normal_matrix;
    const double l = std::sqrt(n[2] * n[2] + n[5] * n[5] + n[8] * n[8]);
    s.rescale = l > 0 ? 1 / l : 1;
  }
  s.normalize = t.normalize;
  for (int u = 0; u < kTexUnits; ++u) {
    s.tex_matrix[u] = t.texture[u].top();
    s.tex_identity[u] = is_identity(s.tex_matrix[u]);
    if (c.textures.texgen_enabled[u]) s.texgen[u] = c.textures.texgen_mode[u];
    s.needs_normal = s.needs_normal || s.texgen[u] != 0;
  }
  s.needs_normal = s.needs_normal || s.lighting;
  const auto& at = c.point.attenuation;
  s.attenuate_points = at[0] != 1 || at[1] != 0 || at[2] != 0;
  s.palette = t.palette_enabled;
  if (s.palette) {
    s.projection = t.projection.top();
    for (int k = 0; k < kMaxPaletteMatrices; ++k) {
      s.palette_matrix[k] = t.palette[k].top();
      s.palette_normal[k] = normal_matrix(s.palette_matrix[k]);
    }
  }
  return s;
}

void transform_position(const TnlSetup& s, const VertexInput& in, FrontVertex& out) {
  if (s.palette) {
    // OES_matrix_palette: the weighted sum of the vertex by each unit's
    // matrix. An index beyond the palette names no matrix: the vertex gets
    // non-finite coordinates and is clipped away (as gles_api drops it).
    out.eye = Vec4{0, 0, 0, 0};
    for (int k = 0; k < in.units; ++k) {
      const double m = in.matrix_index[k];
      if (!(m >= 0 && m < kMaxPaletteMatrices)) {
        out.eye = Vec4{NAN, NAN, NAN, NAN};
        break;
      }
      const Vec4 e = s.palette_matrix[static_cast<size_t>(m)] * in.position;
      for (int j = 0; j < 4; ++j) out.eye[j] += in.weight[k] * e[j];
    }
    out.clip = s.projection * out.eye;
  } else {
    out.eye = s.modelview * in.position;
    out.clip = s.mvp * in.position;
  }
  out.window.fog = std::fabs(out.eye[2]);
}

void shade_vertex(const Context& c, const TnlSetup& s, const VertexInput& in, FrontVertex& out) {
  std::array<double, 3> n{0, 0, 1};
  if (s.palette) {
    // The normal by each unit's inverse transpose, weighted as the position
    // was (and as far: up to the first index naming no matrix).
    n = {0, 0, 0};
    for (int k = 0; k < in.units; ++k) {
      const double m = in.matrix_index[k];
      if (!(m >= 0 && m < kMaxPaletteMatrices)) break;
      const std::array<double, 3> pn = times(s.palette_normal[static_cast<size_t>(m)], in.normal);
      for (int j = 0; j < 3; ++j) n[j] += in.weight[k] * pn[j];
    }
  } else if (s.needs_normal) {
    n = times(s.normal_matrix, in.normal);
  }
  if (s.needs_normal) {
    if (s.normalize) {
      const double l = std::sqrt(dot3(n.data(), n.data()));
      if (l > 0)
        for (double& x : n) x /= l;
    } else {
      for (double& x : n) x *= s.rescale;
    }
  }

  for (int u = 0; u < kTexUnits; ++u) {
    Vec4 t = in.tex[u];
    if (s.texgen[u] == GL_NORMAL_MAP_OES) {
      t = {n[0], n[1], n[2], t[3]};
    } else if (s.texgen[u] == GL_REFLECTION_MAP_OES) {
      // OES_texture_cube_map: r = u - 2 n (n . u), u the unit eye vector.
      double e[3] = {out.eye[0], out.eye[1], out.eye[2]};
      const double l = std::sqrt(dot3(e, e));
      if (l > 0)
        for (double& x : e) x /= l;
      const double d = 2 * dot3(n.data(), e);
      t = {e[0] - d * n[0], e[1] - d * n[1], e[2] - d * n[2], t[3]};
    }
    out.window.tex[u] = s.tex_identity[u] ? t : s.tex_matrix[u] * t;
  }

  if (!s.lighting) {
    Vec4 col;
    for (int k = 0; k < 4; ++k) col[k] = clamp01(in.color[k]);
    out.window.color = out.back_color = col;
  } else {
    out.window.color = light_face(c, s, c.lighting.material[0], in.color, out.eye, n);
    if (s.two_side) {
      const std::array<double, 3> back{-n[0], -n[1], -n[2]};
      out.back_color = light_face(c, s, c.lighting.material[1], in.color, out.eye, back);
    } else {
      out.back_color = out.window.color;
    }
  }

  // GL 3.3: derived size = clamp(size * sqrt(1 / (a + b d + c d^2))), d the
  // eye distance, then clamped to the supported range. The fade threshold
  // only acts with multisampling, which simDavid's surfaces do not have.
  double size = in.point_size;
  if (s.attenuate_points) {
    const auto& at = c.point.attenuation;
    const double d = std::sqrt(dot3(out.eye.data(), out.eye.data()));
    const double q = at[0] + at[1] * d + at[2] * d * d;
    size = q > 0 ? size * std::sqrt(1 / q) : size;
  }
  size = std::clamp(std::clamp(size, c.point.size_min, c.point.size_max), kMinPointSize, kMaxPointSize);
  out.window.point_size = size;
}

}  // namespace simdavid
