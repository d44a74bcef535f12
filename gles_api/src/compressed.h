// The compressed texture formats (compressed.cpp) as queries and tests see
// them.
#pragma once

#include <GLES/gl.h>

#include <cstdint>

namespace gles {

// The ten OES_compressed_paletted_texture formats and GL_ETC1_RGB8_OES.
inline constexpr uint32_t kCompressedFormatCount = 11;

// GL_COMPRESSED_TEXTURE_FORMATS into out (kCompressedFormatCount values).
void compressed_formats(GLint* out);

// Decodes one 8-byte ETC1 block into 4 x 4 RGBA8 texels (row-major, R in
// the low byte, alpha 255).
void decode_etc1_block(const uint8_t* block, uint32_t* rgba);

}  // namespace gles
