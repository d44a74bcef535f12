// The feature list of issue 3 (items 2-4) as data: one id per feature that a
// scene or an API case can claim to cover. docs/CONFORMANCE.md's table is
// generated from this list, the scene table and the API case table
// (gen_conformance_doc.py), so the document cannot drift from the suite.
#pragma once

namespace conform {

struct Feature {
  const char* id;    // short tag used by scenes and API cases
  int item;          // item of issue 3: 2 core entry points, 3 extensions, 4 EGL
  const char* text;  // what the feature is, as the issue words it
};

inline constexpr Feature kFeatures[] = {
    {"matrix_stack", 2, "Matrix stacks (modelview >= 16, projection and texture >= 2 per unit), Load/Mult/Push/Pop"},
    {"transform", 2, "Translate/Rotate/Scale, Frustum/Ortho, float and fixed variants"},
    {"viewport", 2, "Viewport and depth range"},
    {"light_directional", 2, "Directional lights"},
    {"light_point", 2, "Point lights with constant/linear/quadratic attenuation"},
    {"light_spot", 2, "Spot lights (cutoff, exponent up to 128)"},
    {"light_eight", 2, "All 8 lights at once"},
    {"light_two_side", 2, "Two-sided lighting"},
    {"color_material", 2, "Colour material"},
    {"light_model_ambient", 2, "Light-model ambient, materials (ambient, diffuse, specular, emission, shininess 128)"},
    {"normalize", 2, "NORMALIZE and RESCALE_NORMAL"},
    {"clip_plane", 2, "User clip planes and frustum clipping"},
    {"cull", 2, "Face culling and front face"},
    {"polygon_offset", 2, "Polygon offset"},
    {"points", 2, "Points: size, distance attenuation, min/max, fade threshold"},
    {"point_smooth", 2, "Point smoothing (antialiased points)"},
    {"lines", 2, "Lines: width, strips, loops"},
    {"line_smooth", 2, "Line smoothing (antialiased lines)"},
    {"prim_modes", 2, "All primitive modes"},
    {"shade_model", 2, "Flat and smooth shading"},
    {"vertex_types", 2, "Client vertex arrays of every legal type incl. GL_FIXED and GL_BYTE"},
    {"buffer_objects", 2, "Buffer objects (vertex and index data)"},
    {"draw_elements", 2, "DrawArrays and DrawElements (ubyte/ushort)"},
    {"tex_formats", 2, "TexImage2D with every legal format/type"},
    {"tex_subimage", 2, "TexSubImage2D"},
    {"tex_copy", 2, "CopyTexImage2D and CopyTexSubImage2D"},
    {"tex_params", 2, "Texture parameters: every filter and wrap mode"},
    {"generate_mipmap", 2, "GL_GENERATE_MIPMAP"},
    {"tex_paletted", 2, "Paletted compressed textures (OES_compressed_paletted_texture)"},
    {"tex_env", 2, "Texture env modes MODULATE/REPLACE/DECAL/BLEND/ADD"},
    {"tex_combine", 2, "COMBINE and DOT3 env modes"},
    {"multitexture", 2, "Two texture units"},
    {"fog", 2, "Fog LINEAR/EXP/EXP2"},
    {"alpha_test", 2, "Alpha test"},
    {"stencil", 2, "Stencil test and operations"},
    {"depth", 2, "Depth test functions and mask"},
    {"blend", 2, "Blending (every factor)"},
    {"dither", 2, "Dither"},
    {"logic_op", 2, "Logic op"},
    {"color_mask", 2, "Colour mask"},
    {"scissor", 2, "Scissor"},
    {"clear", 2, "Clear of colour, depth and stencil"},
    {"sample_coverage", 2, "Sample coverage accepted per spec"},
    {"read_pixels", 2, "ReadPixels incl. the implementation read format"},
    {"hints", 2, "Hints, Flush/Finish"},
    {"queries", 2, "Every glGet*/glIs* query, GetString"},
    {"errors", 2, "GetError with the exact error for each invalid enum/value/operation, state unchanged"},
    {"configs", 2, "RGBA8888 and RGB565 render targets"},
    {"oes_read_format", 3, "OES_read_format"},
    {"oes_query_matrix", 3, "OES_query_matrix"},
    {"oes_matrix_get", 3, "OES_matrix_get"},
    {"oes_point_sprite", 3, "OES_point_sprite"},
    {"oes_point_size_array", 3, "OES_point_size_array"},
    {"oes_draw_texture", 3, "OES_draw_texture"},
    {"oes_fbo", 3, "OES_framebuffer_object (render to texture)"},
    {"oes_crossbar", 3, "OES_texture_env_crossbar"},
    {"oes_blend_subtract", 3, "OES_blend_subtract"},
    {"oes_blend_separate", 3, "OES_blend_func_separate and OES_blend_equation_separate"},
    {"oes_stencil_wrap", 3, "OES_stencil_wrap"},
    {"oes_cube_map", 3, "OES_texture_cube_map (environment mapping with texgen)"},
    {"oes_etc1", 3, "OES_compressed_ETC1_RGB8_texture"},
    {"oes_packed_depth_stencil", 3, "OES_packed_depth_stencil"},
    {"oes_element_index_uint", 3, "OES_element_index_uint"},
    {"oes_matrix_palette", 3, "OES_matrix_palette (vertex skinning; Mesa lacks it: CPU float reference)"},
    {"egl_display", 4, "eglGetDisplay / eglGetPlatformDisplay (EGL_PLATFORM_SURFACELESS_MESA), Initialize/Terminate"},
    {"egl_configs", 4, "Configs (RGBA8888+D24S8, RGB565, with and without depth/stencil), Choose/Get/GetConfigAttrib"},
    {"egl_pbuffer", 4, "Pbuffer surfaces, QuerySurface"},
    {"egl_surfaceless", 4, "Surfaceless contexts (EGL_KHR_surfaceless_context)"},
    {"egl_context", 4, "CreateContext for ES 1, MakeCurrent, GetCurrent*"},
    {"egl_misc", 4, "SwapBuffers, SwapInterval, GetProcAddress, QueryString, GetError"},
    {"egl_window", 4, "Window surfaces on the board's display (no Mesa peer on the surfaceless platform)"},
};

}  // namespace conform
