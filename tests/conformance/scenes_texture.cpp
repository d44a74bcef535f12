// Texture scenes: every legal format/type of TexImage2D, sub-images,
// copies from the framebuffer, filters and wraps, mipmaps (uploaded,
// generated, LOD selection), paletted and ETC1 compressed textures, unpack
// alignment. Magnified textures have texel edges between pixel centres so
// that texel selection is not a matter of rounding.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "scene_util.h"

namespace conform {
namespace {

std::vector<uint8_t> pattern(int w, int h) {
  std::vector<uint8_t> p(static_cast<size_t>(w * h * 4));
  fill_pattern(w, h, p.data());
  return p;
}

// The 8x8 pattern converted to format/type (ES 1.1 table 3.4) and drawn over
// the whole frame with MODULATE by white.
void format_scene(const Frame& f, GLenum format, GLenum type) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  const std::vector<uint8_t> rgba = pattern(8, 8);
  std::vector<uint8_t> bytes;
  std::vector<uint16_t> shorts;
  for (size_t i = 0; i < 64; ++i) {
    const uint8_t* p = &rgba[i * 4];
    switch (type) {
      case GL_UNSIGNED_SHORT_5_6_5:
        shorts.push_back(static_cast<uint16_t>((p[0] >> 3) << 11 | (p[1] >> 2) << 5 | p[2] >> 3));
        break;
      case GL_UNSIGNED_SHORT_4_4_4_4:
        shorts.push_back(static_cast<uint16_t>((p[0] >> 4) << 12 | (p[1] >> 4) << 8 | (p[2] >> 4) << 4 | p[3] >> 4));
        break;
      case GL_UNSIGNED_SHORT_5_5_5_1:
        shorts.push_back(static_cast<uint16_t>((p[0] >> 3) << 11 | (p[1] >> 3) << 6 | (p[2] >> 3) << 1 | p[3] >> 7));
        break;
      default:
        if (format == GL_RGBA) bytes.insert(bytes.end(), p, p + 4);
        if (format == GL_RGB) bytes.insert(bytes.end(), p, p + 3);
        if (format == GL_LUMINANCE_ALPHA) bytes.insert(bytes.end(), {p[0], p[3]});
        if (format == GL_LUMINANCE) bytes.push_back(p[1]);
        if (format == GL_ALPHA) bytes.push_back(p[3]);
    }
  }
  make_texture(8, 8, format, type, shorts.empty() ? static_cast<const void*>(bytes.data()) : shorts.data());
  glEnable(GL_TEXTURE_2D);
  glColor4f(1, 1, 1, 1);
  rect_tex(0, 0, static_cast<float>(f.width), static_cast<float>(f.height));
}
void tex_rgba(const Frame& f) { format_scene(f, GL_RGBA, GL_UNSIGNED_BYTE); }
void tex_rgb(const Frame& f) { format_scene(f, GL_RGB, GL_UNSIGNED_BYTE); }
void tex_rgb565(const Frame& f) { format_scene(f, GL_RGB, GL_UNSIGNED_SHORT_5_6_5); }
void tex_rgba4444(const Frame& f) { format_scene(f, GL_RGBA, GL_UNSIGNED_SHORT_4_4_4_4); }
void tex_rgba5551(const Frame& f) { format_scene(f, GL_RGBA, GL_UNSIGNED_SHORT_5_5_5_1); }
void tex_luminance_alpha(const Frame& f) { format_scene(f, GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE); }
void tex_luminance(const Frame& f) { format_scene(f, GL_LUMINANCE, GL_UNSIGNED_BYTE); }
void tex_alpha(const Frame& f) { format_scene(f, GL_ALPHA, GL_UNSIGNED_BYTE); }

// TexSubImage2D: two regions of an 8x8 RGBA texture replaced, one of them
// from rows padded to UNPACK_ALIGNMENT 8; a 565 texture updated likewise.
void tex_subimage(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  make_pattern(8);
  const GLubyte red[4 * 3 * 2] = {255, 0, 0, 255, 255, 0, 0, 255, 255, 0, 0, 255,
                                  200, 0, 0, 255, 200, 0, 0, 255, 200, 0, 0, 255};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 1, 2, 3, 2, GL_RGBA, GL_UNSIGNED_BYTE, red);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
  GLubyte padded[2 * 8];  // 2 rows of one RGBA texel, each padded to 8 bytes
  for (int r = 0; r < 2; ++r) {
    const GLubyte row[8] = {0, static_cast<GLubyte>(255 - 100 * r), 255, 255, 0xcd, 0xcd, 0xcd, 0xcd};
    std::copy(row, row + 8, padded + r * 8);
  }
  glTexSubImage2D(GL_TEXTURE_2D, 0, 6, 5, 1, 2, GL_RGBA, GL_UNSIGNED_BYTE, padded);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 32, 64);
  const std::vector<uint16_t> blue(16, 0x001f);
  make_texture(4, 4, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, blue.data());
  const uint16_t yellow[2] = {0xffe0, 0xffe0};
  glTexSubImage2D(GL_TEXTURE_2D, 0, 2, 1, 1, 2, GL_RGB, GL_UNSIGNED_SHORT_5_6_5, yellow);
  rect_tex(32, 0, 64, 64);
}

// CopyTexImage2D of a drawn region (with an offset), then CopyTexSubImage2D
// of another region into it; the texture is drawn after clearing.
void draw_source() {
  const GLubyte c[4][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 0, 255}};
  rect_colors(0, 0, 64, 64, c);
  glColor4f(1, 1, 1, 1);
  rect(8, 8, 16, 24);
}

void tex_copy_image(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  draw_source();
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 32, 32, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 64, 64);
}

void tex_copy_subimage(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  make_pattern(16);
  draw_source();
  glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 4, 2, 6, 6, 8, 10);
  glClear(GL_COLOR_BUFFER_BIT);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 64, 64);
}

void tex_linear_mag(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  make_pattern(4);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 32, 64);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  rect_tex(32, 0, 64, 64);
}

// Each combination of REPEAT and CLAMP_TO_EDGE on s and t, coordinates from
// -0.5 to 1.5 so both wrap and clamp show.
void tex_wraps(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  make_pattern(4);
  glEnable(GL_TEXTURE_2D);
  for (int k = 0; k < 4; ++k) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, (k & 1) ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, (k & 2) ? GL_CLAMP_TO_EDGE : GL_REPEAT);
    const float x = static_cast<float>((k & 1) * 32), y = static_cast<float>((k >> 1) * 32);
    rect_tex(x, y, x + 32, y + 32, -0.5f, -0.5f, 1.5f, 1.5f);
  }
}

// A full mip chain of a 32x32 checker, each level the box filter of the
// one above, uploaded level by level.
void upload_box_chain(int size) {
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  std::vector<uint8_t> level(static_cast<size_t>(size * size * 4));
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      uint8_t* p = &level[static_cast<size_t>((y * size + x) * 4)];
      const bool on = ((x / 4) ^ (y / 4)) & 1;
      p[0] = on ? 255 : 20;
      p[1] = static_cast<uint8_t>(x * 255 / (size - 1));
      p[2] = on ? 60 : 230;
      p[3] = 255;
    }
  for (int l = 0, s = size; s >= 1; ++l, s /= 2) {
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, level.data());
    const int n = s / 2;
    std::vector<uint8_t> next(static_cast<size_t>(std::max(n, 1) * std::max(n, 1) * 4));
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (int c = 0; c < 4; ++c) {
          int sum = 0;
          for (int k = 0; k < 4; ++k)
            sum += level[static_cast<size_t>(((2 * y + k / 2) * s + 2 * x + k % 2) * 4 + c)];
          next[static_cast<size_t>((y * n + x) * 4 + c)] = static_cast<uint8_t>((sum + 2) / 4);
        }
    level.swap(next);
  }
}

// The six minification filters on strips of a plane receding in perspective.
void tex_min_filters(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  perspective(f, 60, 0.5f, 20);
  upload_box_chain(32);
  glEnable(GL_TEXTURE_2D);
  const GLenum filters[] = {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST,
                            GL_NEAREST_MIPMAP_LINEAR, GL_LINEAR_MIPMAP_LINEAR};
  glTranslatef(0, -0.6f, -1.5f);
  glRotatef(-72, 1, 0, 0);
  for (int i = 0; i < 6; ++i) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, static_cast<GLint>(filters[i]));
    const float x = -1.5f + 0.5f * static_cast<float>(i);
    rect_tex(x, -1, x + 0.5f, 12, 0, 0, 1, 12);
  }
}

// LOD selection at exact power-of-two minifications (1, 1/2, 1/4, 1/8) of
// a chain whose levels have distinct colours: the level is not a rounding
// question, so nearest-mipmap-nearest must pick the same level on both.
void tex_lod_levels(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  const GLubyte colors[6][4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255},
                                {255, 255, 0, 255}, {0, 255, 255, 255}, {255, 0, 255, 255}};
  for (int l = 0, s = 32; s >= 1; ++l, s /= 2) {
    std::vector<GLubyte> texels(static_cast<size_t>(s * s * 4));
    for (int i = 0; i < s * s; ++i)
      for (int c = 0; c < 4; ++c) texels[static_cast<size_t>(i * 4 + c)] = colors[l][c];
    glTexImage2D(GL_TEXTURE_2D, l, GL_RGBA, s, s, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels.data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 32, 32, 64);  // 1:1, level 0
  rect_tex(32, 48, 48, 64);  // 1/2, level 1
  rect_tex(32, 32, 40, 40);  // 1/4, level 2
  rect_tex(48, 32, 52, 36);  // 1/8, level 3
  rect_tex(0, 0, 64, 32, 0, 0, 1, 0.5f);  // magnified 2x: level 0, MAG_FILTER
}

// GL_GENERATE_MIPMAP: the chain is derived from level 0 at upload, then
// used at exact 1/2 and 1/4 minification (a box filter on both stacks).
void tex_generate_mipmap(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  const std::vector<uint8_t> level0 = pattern(32, 32);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, level0.data());
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 32, 32);
  rect_tex(32, 0, 48, 16);
  rect_tex(32, 32, 40, 40);
  // A sub-image update regenerates the chain too.
  const std::vector<GLubyte> white(8 * 8 * 4, 255);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 8, 8, 8, 8, GL_RGBA, GL_UNSIGNED_BYTE, white.data());
  rect_tex(0, 32, 16, 48);
  rect_tex(48, 48, 56, 56);
}

// Paletted textures: PALETTE4_RGBA8 (16 entries) magnified on the left;
// PALETTE8_R5_G6_B5 with its whole mip chain in one upload (level -3) on
// the right at exact 1/2 minification.
void tex_paletted(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  std::vector<uint8_t> p4(16 * 4 + 8 * 8 / 2);
  for (int i = 0; i < 16; ++i) {
    p4[static_cast<size_t>(i * 4 + 0)] = static_cast<uint8_t>(i * 17);
    p4[static_cast<size_t>(i * 4 + 1)] = static_cast<uint8_t>(255 - i * 17);
    p4[static_cast<size_t>(i * 4 + 2)] = static_cast<uint8_t>((i * 5 % 16) * 17);
    p4[static_cast<size_t>(i * 4 + 3)] = 255;
  }
  for (int i = 0; i < 32; ++i) p4[static_cast<size_t>(64 + i)] = static_cast<uint8_t>(i * 37 + 11);
  GLuint t[2];
  glGenTextures(2, t);
  glBindTexture(GL_TEXTURE_2D, t[0]);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_PALETTE4_RGBA8_OES, 8, 8, 0, static_cast<GLsizei>(p4.size()), p4.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 32, 64);
  std::vector<uint8_t> p8(256 * 2);
  for (int i = 0; i < 256; ++i) {
    const uint16_t c = static_cast<uint16_t>((i & 31) << 11 | ((i * 7) & 63) << 5 | ((255 - i) & 31));
    p8[static_cast<size_t>(i * 2)] = static_cast<uint8_t>(c & 0xff);
    p8[static_cast<size_t>(i * 2 + 1)] = static_cast<uint8_t>(c >> 8);
  }
  for (int s = 8; s >= 1; s /= 2)
    for (int i = 0; i < s * s; ++i) p8.push_back(static_cast<uint8_t>(i * 29 + s * 3));
  glBindTexture(GL_TEXTURE_2D, t[1]);
  glCompressedTexImage2D(GL_TEXTURE_2D, -3, GL_PALETTE8_R5_G6_B5_OES, 8, 8, 0, static_cast<GLsizei>(p8.size()),
                         p8.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  rect_tex(32, 32, 64, 64);
  rect_tex(32, 0, 36, 4);  // 1/2: level 1
}

// ETC1: every 64-bit block is a valid ETC1 block, so pseudo-random blocks
// exercise both modes (individual/differential) and both flip settings.
void tex_etc1(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  std::vector<uint8_t> blocks(4 * 8);  // 8x8 texels = 2x2 blocks
  uint32_t x = 12345;
  for (uint8_t& b : blocks) {
    x = x * 1103515245u + 12345u;
    b = static_cast<uint8_t>(x >> 16);
  }
  GLuint t = 0;
  glGenTextures(1, &t);
  glBindTexture(GL_TEXTURE_2D, t);
  glCompressedTexImage2D(GL_TEXTURE_2D, 0, GL_ETC1_RGB8_OES, 8, 8, 0, static_cast<GLsizei>(blocks.size()),
                         blocks.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glEnable(GL_TEXTURE_2D);
  rect_tex(0, 0, 64, 64);
}

// Rows of odd byte length with UNPACK_ALIGNMENT 1, 2 and 8.
void tex_unpack_alignment(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  glEnable(GL_TEXTURE_2D);
  const int aligns[3] = {1, 2, 8};
  for (int k = 0; k < 3; ++k) {
    const int row = (3 * 4 + aligns[k] - 1) / aligns[k] * aligns[k];  // 4 RGB texels per row
    std::vector<GLubyte> data(static_cast<size_t>(row * 4), 0xcd);
    for (int y = 0; y < 4; ++y)
      for (int xx = 0; xx < 4; ++xx)
        for (int c = 0; c < 3; ++c)
          data[static_cast<size_t>(y * row + xx * 3 + c)] = static_cast<GLubyte>((c == 0 ? xx : c == 1 ? y : k) * 80);
    GLuint t = 0;
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glPixelStorei(GL_UNPACK_ALIGNMENT, aligns[k]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 4, 4, 0, GL_RGB, GL_UNSIGNED_BYTE, data.data());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    rect_tex(static_cast<float>(k * 20), 0, static_cast<float>(k * 20 + 20), 20);
  }
}

// Texture objects: two textures bound alternately, one deleted and its name
// reused, the default texture (name 0) drawn too.
void tex_objects(const Frame& f) {
  clear_frame(0.2f, 0.2f, 0.2f);
  ortho_pixels(f);
  const GLubyte a[4] = {255, 255, 255, 255}, b[4] = {0, 0, 200, 255}, c[4] = {255, 128, 0, 255},
                d[4] = {0, 0, 0, 255};
  const GLuint t1 = make_checker(8, 2, a, b);
  const GLuint t2 = make_checker(8, 4, c, d);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, t1);
  rect_tex(0, 0, 32, 32);
  glBindTexture(GL_TEXTURE_2D, t2);
  rect_tex(32, 0, 64, 32);
  glDeleteTextures(1, &t1);  // t1 is not bound: t2's binding stays
  glBindTexture(GL_TEXTURE_2D, 0);
  make_texture(2, 2, GL_RGBA, GL_UNSIGNED_BYTE, std::vector<GLubyte>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255,
                                                                     255, 255, 255, 0, 255}.data());
  rect_tex(0, 32, 32, 64);
  glBindTexture(GL_TEXTURE_2D, t2);
  rect_tex(32, 32, 64, 64);
}

const Scene kScenes[] = {
    {.name = "tex_rgba_ubyte", .features = "tex_formats", .draw = tex_rgba, .tolerance = &kTexelConvert},
    {.name = "tex_rgb_ubyte", .features = "tex_formats", .draw = tex_rgb, .tolerance = &kTexelConvert},
    {.name = "tex_rgb_565", .features = "tex_formats", .draw = tex_rgb565, .tolerance = &kTexelConvert},
    {.name = "tex_rgba_4444", .features = "tex_formats", .draw = tex_rgba4444, .tolerance = &kTexelConvert},
    {.name = "tex_rgba_5551", .features = "tex_formats", .draw = tex_rgba5551, .tolerance = &kTexelConvert},
    {.name = "tex_luminance_alpha", .features = "tex_formats", .draw = tex_luminance_alpha,
     .tolerance = &kTexelConvert},
    {.name = "tex_luminance", .features = "tex_formats", .draw = tex_luminance, .tolerance = &kTexelConvert},
    {.name = "tex_alpha", .features = "tex_formats", .draw = tex_alpha, .tolerance = &kTexelConvert},
    {.name = "tex_subimage", .features = "tex_subimage", .draw = tex_subimage, .tolerance = &kTexelConvert},
    {.name = "tex_copy_image", .features = "tex_copy", .draw = tex_copy_image, .tolerance = &kSmooth},
    {.name = "tex_copy_subimage", .features = "tex_copy", .draw = tex_copy_subimage, .tolerance = &kSmooth},
    {.name = "tex_linear_mag", .features = "tex_params", .draw = tex_linear_mag, .tolerance = &kTexFiltered},
    {.name = "tex_wraps", .features = "tex_params", .draw = tex_wraps, .tolerance = &kTexelConvert},
    {.name = "tex_min_filters", .features = "tex_params", .draw = tex_min_filters, .tolerance = &kMipmap},
    {.name = "tex_lod_levels", .features = "tex_params", .draw = tex_lod_levels, .tolerance = &kTexelConvert},
    {.name = "tex_generate_mipmap", .features = "generate_mipmap tex_subimage", .draw = tex_generate_mipmap,
     .tolerance = &kTexelConvert},
    {.name = "tex_paletted", .features = "tex_paletted", .draw = tex_paletted, .tolerance = &kTexelConvert},
    {.name = "tex_etc1", .features = "oes_etc1", .draw = tex_etc1, .tolerance = &kTexelConvert,
     .extension = "GL_OES_compressed_ETC1_RGB8_texture"},
    {.name = "tex_unpack_alignment", .features = "tex_formats", .draw = tex_unpack_alignment,
     .tolerance = &kTexelConvert},
    {.name = "tex_objects", .features = "tex_params", .draw = tex_objects, .tolerance = &kTexelConvert},
};

}  // namespace

std::span<const Scene> texture_scenes() { return kScenes; }

}  // namespace conform
