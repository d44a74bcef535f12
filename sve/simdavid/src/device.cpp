// simdavid::Device: the context, its surfaces and frames, the dispatch table
// and the state dump. The dispatch table is filled from sve_trace's
// generated call list, so every gl* entry point (aliases included) points at
// simDavid's own function of the same name.
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "api.h"
#include "simdavid/simdavid.h"

namespace simdavid {

Device::Device(const Options& options) : context_(std::make_unique<Context>(options)) {}

Device::~Device() {
  if (current_context() == context_.get()) set_current_context(nullptr);
}

sve::GlesDispatch Device::dispatch() {
  sve::GlesDispatch d{};
#define SVE_GL_CALL(name, ret, params, args) d.name = &api::name;
#define SVE_GL_ALIAS(name, ret, params, args, core) d.name = &api::core;
#define SVE_EGL_CALL(name, ret, params, args)
#include "sve/call_list.inc"
#undef SVE_GL_CALL
#undef SVE_EGL_CALL
  return d;
}

SurfaceId Device::create_surface(const SurfaceFormat& f) {
  Context& c = *context_;
  SurfaceDesc desc;
  desc.width = f.width;
  desc.height = f.height;
  desc.red = f.red;
  desc.green = f.green;
  desc.blue = f.blue;
  desc.alpha = f.alpha;
  desc.depth = f.depth;
  desc.stencil = f.stencil;
  const BackSurfaceId back = c.raster.create_surface(desc);
  const SurfaceId id = c.next_surface++;
  c.surfaces[id] = back;
  return id;
}

void Device::destroy_surface(SurfaceId id) {
  Context& c = *context_;
  auto it = c.surfaces.find(id);
  if (it == c.surfaces.end()) throw std::invalid_argument("simdavid: no surface " + std::to_string(id));
  if (c.bound_surface == id) c.bound_surface = kNoSurface;
  c.destroy_back(it->second);
  c.surfaces.erase(it);
}

void Device::make_current(SurfaceId id) {
  Context& c = *context_;
  set_current_context(&c);
  if (id == c.bound_surface) return;
  if (id == kNoSurface) {
    c.bind_back(0);
    c.bound_surface = kNoSurface;
    return;
  }
  auto it = c.surfaces.find(id);
  if (it == c.surfaces.end()) throw std::invalid_argument("simdavid: no surface " + std::to_string(id));
  c.bind_back(it->second);
  c.bound_surface = id;
  // EGL 3.7.3: the first time a context is made current, viewport and
  // scissor become the surface's size.
  if (!c.viewport_initialised) {
    const SurfaceDesc* s = c.raster.surface();
    c.viewport.width = c.raster_state.scissor_width = static_cast<int32_t>(s->width);
    c.viewport.height = c.raster_state.scissor_height = static_cast<int32_t>(s->height);
    c.viewport_initialised = true;
  }
}

void Device::read_frame(Frame& f) const {
  // The surface made current, also while a framebuffer object is bound
  // (the frame eglSwapBuffers would present).
  Context& c = *context_;
  auto it = c.surfaces.find(c.bound_surface);
  const BackSurfaceId drawing = c.back_bound;
  c.bind_back(it == c.surfaces.end() ? 0 : it->second);
  const SurfaceDesc* s = c.raster.surface();
  f.width = s ? s->width : 0;
  f.height = s ? s->height : 0;
  const size_t n = static_cast<size_t>(f.width) * f.height * 4;
  f.rgba8.resize(n);
  f.rgba_float.resize(c.raster.has_float_colour() ? n : 0);
  if (s) {
    const auto w = static_cast<int32_t>(s->width), h = static_cast<int32_t>(s->height);
    c.raster.read_pixels(0, 0, w, h, f.rgba8.data());
    if (!f.rgba_float.empty()) c.raster.read_pixels_float(0, 0, w, h, f.rgba_float.data());
  }
  c.bind_back(drawing);
}

Frame Device::read_frame() const {
  Frame f;
  read_frame(f);
  return f;
}

void Device::swap(Frame* presented) {
  if (presented) read_frame(*presented);
  Context& c = *context_;
  c.geometry_trace.end_frame(c.frame_index++);
  c.geometry_trace.flush();
  c.raster.flush_traces();
}

Frame Device::swap() {
  Frame f;
  swap(&f);
  return f;
}

const OpCounts& Device::counts() const { return context_->counts; }
void Device::reset_counts() { context_->counts = {}; }
Context& Device::context() { return *context_; }

namespace {

using nlohmann::json;

json mat(const Mat4& m) { return json(m.m); }

}  // namespace

std::string Device::dump_state() const {
  const Context& c = *context_;
  json j;
  j["draw_index"] = c.draw_index;
  j["frame_index"] = c.frame_index;
  j["transform"] = {{"matrix_mode", c.transform.matrix_mode},
                    {"modelview", mat(c.transform.modelview.top())},
                    {"projection", mat(c.transform.projection.top())},
                    {"texture", {mat(c.transform.texture[0].top()), mat(c.transform.texture[1].top())}},
                    {"normalize", c.transform.normalize},
                    {"rescale_normal", c.transform.rescale_normal},
                    {"clip_enabled", c.transform.clip_enabled},
                    {"clip_planes_eye", c.transform.clip_plane}};
  j["viewport"] = {{"x", c.viewport.x},         {"y", c.viewport.y},       {"width", c.viewport.width},
                   {"height", c.viewport.height}, {"near", c.viewport.near}, {"far", c.viewport.far}};
  json lights = json::array();
  for (int i = 0; i < kMaxLights; ++i) {
    if (!c.lighting.light_enabled[i]) continue;
    const Light& l = c.lighting.light[i];
    lights.push_back({{"light", i},
                      {"ambient", l.ambient},
                      {"diffuse", l.diffuse},
                      {"specular", l.specular},
                      {"position_eye", l.position},
                      {"spot_direction_eye", l.spot_direction},
                      {"spot_exponent", l.spot_exponent},
                      {"spot_cutoff", l.spot_cutoff},
                      {"attenuation", {l.constant_attenuation, l.linear_attenuation, l.quadratic_attenuation}}});
  }
  json materials = json::array();
  for (const Material& m : c.lighting.material)
    materials.push_back({{"ambient", m.ambient},
                         {"diffuse", m.diffuse},
                         {"specular", m.specular},
                         {"emission", m.emission},
                         {"shininess", m.shininess}});
  j["lighting"] = {{"enabled", c.lighting.enabled},
                   {"two_side", c.lighting.two_side},
                   {"color_material", c.lighting.color_material},
                   {"model_ambient", c.lighting.model_ambient},
                   {"shade_model", c.lighting.shade_model == GL_FLAT ? "flat" : "smooth"},
                   {"lights", lights},
                   {"materials_front_back", materials}};
  j["current"] = {{"color", c.current.color}, {"normal", c.current.normal}, {"texcoord", c.current.texcoord}};
  auto array = [](const ClientArray& a) {
    return json{{"enabled", a.enabled}, {"size", a.size},     {"type", a.type},
                {"stride", a.stride},   {"buffer", a.buffer}};
  };
  j["arrays"] = {{"vertex", array(c.arrays.vertex)},
                 {"normal", array(c.arrays.normal)},
                 {"color", array(c.arrays.color)},
                 {"texcoord", {array(c.arrays.texcoord[0]), array(c.arrays.texcoord[1])}},
                 {"point_size", array(c.arrays.point_size)},
                 {"array_buffer", c.arrays.array_buffer},
                 {"element_buffer", c.arrays.element_buffer}};
  j["textures"] = {{"active", c.textures.active},
                   {"enabled_2d", c.textures.enabled_2d},
                   {"enabled_cube", c.textures.enabled_cube},
                   {"bound_2d", c.textures.bound_2d},
                   {"bound_cube", c.textures.bound_cube},
                   {"texgen_enabled", c.textures.texgen_enabled}};
  j["polygon"] = {{"cull", c.polygon.cull},
                  {"cull_face", c.polygon.cull_face},
                  {"front_face", c.polygon.front_face == GL_CCW ? "ccw" : "cw"},
                  {"offset_fill", c.polygon.offset_fill},
                  {"offset_factor", c.polygon.offset_factor},
                  {"offset_units", c.polygon.offset_units}};
  j["point"] = {{"size", c.point.size},
                {"min", c.point.size_min},
                {"max", c.point.size_max},
                {"fade_threshold", c.point.fade_threshold},
                {"attenuation", c.point.attenuation}};
  j["raster"] = state_words(api::draw_raster_state(c), c.polygon.cull_face, c.polygon.cull, c.polygon.front_face);
  j["clear"] = {{"color", c.clear_values.color_value},
                {"depth", c.clear_values.depth_value},
                {"stencil", c.clear_values.stencil_value}};
  j["framebuffer_object"] = c.fbo.bound;
  return j.dump(2);
}

}  // namespace simdavid
