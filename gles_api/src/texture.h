// What the texture entry points share (texture.cpp owns the objects and the
// chains; compressed.cpp, pixels.cpp and fbo.cpp specify and read levels
// through these): target resolution, level specification, texel writes and
// reads with format conversion, completeness, mipmap generation.
#pragma once

#include <GLES/gl.h>
#include <GLES/glext.h>

#include <cstdint>

#include "context.h"
#include "pixels.h"

namespace gles {

// The object and face an image target (GL_TEXTURE_2D or a
// GL_TEXTURE_CUBE_MAP_*_OES face) names on the active unit; false when the
// target is none of them (GL_INVALID_ENUM).
bool image_target(Context& ctx, GLenum target, TextureObject** obj, uint32_t* face);
inline bool is_cube_face(GLenum target) {
  return target >= GL_TEXTURE_CUBE_MAP_POSITIVE_X_OES && target <= GL_TEXTURE_CUBE_MAP_NEGATIVE_Z_OES;
}

// log2 of a power of two in [1, 2^kMaxTexLog2], else false.
bool log2_exact(GLsizei v, uint8_t* out);

// Checks level/size/border for a new image (GL_INVALID_VALUE cases) and
// gives the log2 size: square for a cube face.
GLenum check_image_size(GLenum target, GLint level, GLsizei width, GLsizei height, GLint border, uint8_t* lw,
                        uint8_t* lh);

// Gives level `level` of `face` the format and size (lw, lh): keeps the
// chain when it fits, else reallocates it (the other levels become
// undefined). GL_NO_ERROR, GL_OUT_OF_MEMORY, or GL_INVALID_OPERATION
// without a device. Marks the level defined; contents undefined.
GLenum specify_level(Context& ctx, TextureObject& t, uint32_t face, uint32_t level, hw::emdavid::TexFormat format,
                     uint8_t lw, uint8_t lh);

// Width/height of a defined level; false when the level is undefined.
bool level_size(const TextureObject& t, uint32_t face, uint32_t level, uint32_t* w, uint32_t* h);

// Writes a w x h rectangle at (x, y) of a level from client pixels of
// layout `src` with row pitch `pitch`, converting when the layout is not
// the texture's. Converts through TextureState::row[0..2]; callers may
// keep their source in row[3]. Call level_changed() when the level is done.
void write_rows(Context& ctx, TextureObject& t, uint32_t face, uint32_t level, uint32_t x, uint32_t y, uint32_t w,
                uint32_t h, PixelLayout src, const uint8_t* pixels, uint32_t pitch);
// After a level changed: GL_GENERATE_MIPMAP's rebuild when it is level 0.
void level_changed(Context& ctx, TextureObject& t, uint32_t face, uint32_t level);
// Box-filters levels 1.. of `face` from level 0 (glGenerateMipmapOES and
// GL_GENERATE_MIPMAP).
void generate_mipmap(Context& ctx, TextureObject& t, uint32_t face);

// Graphics-memory address of a level.
uint32_t level_addr(const TextureObject& t, uint32_t face, uint32_t level);
// Levels in the full chain of the object's geometry.
inline uint32_t chain_levels(const TextureObject& t) { return (t.log2_w > t.log2_h ? t.log2_w : t.log2_h) + 1u; }

// Levels the sampler may use (0: the texture is incomplete for its filter;
// a cube map also needs six square faces of one size).
uint32_t usable_levels(const TextureObject& t);

// Renders the triangles that may still sample texture memory about to be
// rewritten or freed.
void drain(Context& ctx);

// The sampler half of RasterState.tex[unit] from the unit's enables,
// bindings and object (validate() calls it when kNewTexture is dirty; the
// environment half stays there): true when the unit samples a complete
// texture. A cube map enabled on the unit hides its 2D texture.
bool derive_sampler(const Context& ctx, uint32_t unit, ddi::TextureUnitState* hw);

// The pool's initial objects (create_context) and the release of every
// chain (destroy_context).
void init_textures(Context& ctx);
void release_textures(Context& ctx);

}  // namespace gles
