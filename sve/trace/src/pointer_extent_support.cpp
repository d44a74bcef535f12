#include "pointer_extent_support.h"

namespace sve {

void check_pointer_param(const Call& call, std::size_t param) {
  const CallInfo& info = call_info(call.id);
  if (param >= info.params.size() || param >= call.args.size() ||
      (info.params[param].kind != ArgKind::ConstPointer && info.params[param].kind != ArgKind::OutPointer)) {
    throw std::invalid_argument("pointer_extent: parameter " + std::to_string(param) + " of " +
                                std::string(info.name) + " is not a pointer");
  }
}

std::size_t setter_count(uint64_t pname) {
  switch (pname) {
    case GL_AMBIENT:
    case GL_DIFFUSE:
    case GL_SPECULAR:
    case GL_POSITION:
    case GL_EMISSION:
    case GL_AMBIENT_AND_DIFFUSE:
    case GL_FOG_COLOR:
    case GL_TEXTURE_ENV_COLOR:
    case GL_LIGHT_MODEL_AMBIENT:
    case GL_TEXTURE_CROP_RECT_OES:
      return 4;
    case GL_SPOT_DIRECTION:
    case GL_POINT_DISTANCE_ATTENUATION:
      return 3;
    default:
      return 1;
  }
}

std::size_t get_count(uint64_t pname, const GlState& state) {
  switch (pname) {
    case GL_MODELVIEW_MATRIX:
    case GL_PROJECTION_MATRIX:
    case GL_TEXTURE_MATRIX:
    case GL_MODELVIEW_MATRIX_FLOAT_AS_INT_BITS_OES:
    case GL_PROJECTION_MATRIX_FLOAT_AS_INT_BITS_OES:
    case GL_TEXTURE_MATRIX_FLOAT_AS_INT_BITS_OES:
      return 16;
    case GL_COLOR_CLEAR_VALUE:
    case GL_COLOR_WRITEMASK:
    case GL_CURRENT_COLOR:
    case GL_CURRENT_TEXTURE_COORDS:
    case GL_FOG_COLOR:
    case GL_LIGHT_MODEL_AMBIENT:
    case GL_SCISSOR_BOX:
    case GL_VIEWPORT:
      return 4;
    case GL_CURRENT_NORMAL:
    case GL_POINT_DISTANCE_ATTENUATION:
      return 3;
    case GL_ALIASED_LINE_WIDTH_RANGE:
    case GL_ALIASED_POINT_SIZE_RANGE:
    case GL_DEPTH_RANGE:
    case GL_MAX_VIEWPORT_DIMS:
    case GL_SMOOTH_LINE_WIDTH_RANGE:
    case GL_SMOOTH_POINT_SIZE_RANGE:
      return 2;
    case GL_COMPRESSED_TEXTURE_FORMATS:
      return as_size(state.integer(GL_NUM_COMPRESSED_TEXTURE_FORMATS));
    default:
      return 1;
  }
}

PointerExtent index_extent(int64_t n, uint64_t type, const GlState& state) {
  if (state.integer(GL_ELEMENT_ARRAY_BUFFER_BINDING) != 0) return {PointerUse::BufferOffset, 0};
  const std::size_t size = type == GL_UNSIGNED_BYTE ? 1 : type == GL_UNSIGNED_SHORT ? 2 : 4;
  return input(as_size(n) * size);
}

PointerExtent array_or_offset(const GlState& state) {
  if (state.integer(GL_ARRAY_BUFFER_BINDING) != 0) return {PointerUse::BufferOffset, 0};
  return {PointerUse::ClientArray, 0};
}

std::size_t array_element_bytes(int32_t size, uint32_t type) {
  std::size_t component = 4;
  switch (type) {
    case GL_BYTE:
    case GL_UNSIGNED_BYTE: component = 1; break;
    case GL_SHORT:
    case GL_UNSIGNED_SHORT: component = 2; break;
    default: component = 4; break;  // GL_FLOAT, GL_FIXED
  }
  return size > 0 ? static_cast<std::size_t>(size) * component : 0;
}

std::size_t array_stride(const ClientArrayCall& a) {
  return a.stride > 0 ? static_cast<std::size_t>(a.stride) : array_element_bytes(a.size, a.type);
}

std::size_t image_bytes(int32_t width, int32_t height, uint32_t format, uint32_t type, int32_t alignment) {
  if (width <= 0 || height <= 0) return 0;
  std::size_t components = 4;
  switch (format) {
    case GL_ALPHA:
    case GL_LUMINANCE: components = 1; break;
    case GL_LUMINANCE_ALPHA: components = 2; break;
    case GL_RGB: components = 3; break;
    default: components = 4; break;  // GL_RGBA, GL_BGRA_EXT
  }
  std::size_t pixel = components;  // GL_UNSIGNED_BYTE
  if (type == GL_UNSIGNED_SHORT_5_6_5 || type == GL_UNSIGNED_SHORT_4_4_4_4 || type == GL_UNSIGNED_SHORT_5_5_5_1) {
    pixel = 2;
  } else if (type == GL_FLOAT) {
    pixel = components * 4;
  }
  const std::size_t align = alignment == 1 || alignment == 2 || alignment == 8 ? static_cast<std::size_t>(alignment) : 4;
  const std::size_t row = static_cast<std::size_t>(width) * pixel;
  const std::size_t padded = (row + align - 1) / align * align;
  // The last row is not padded (GL 1.5, 3.6.4: the image is w*h pixels from
  // the first, rows `padded` apart).
  return padded * static_cast<std::size_t>(height - 1) + row;
}

}  // namespace sve
