#include "trace_builder.h"

#include <EGL/egl.h>
#include <GLES/gl.h>

#include <cstring>
#include <stdexcept>
#include <string>

namespace replay_test {

using sve::ArgKind;

namespace {

void assign(sve::Arg& a, double v) {
  switch (a.kind) {
    case ArgKind::Float:
    case ArgKind::Clampf: a.f = static_cast<float>(v); break;
    case ArgKind::Int:
    case ArgKind::Sizei:
    case ArgKind::Intptr:
    case ArgKind::Sizeiptr:
    case ArgKind::Fixed: a.i = static_cast<int64_t>(v); break;
    default: a.u = static_cast<uint64_t>(v); break;
  }
}

sve::MemoryBlock block(uint64_t address, const void* data, size_t size) {
  sve::MemoryBlock b{address, std::vector<uint8_t>(size)};
  std::memcpy(b.bytes.data(), data, size);
  return b;
}

}  // namespace

sve::Call TraceBuilder::make(std::string_view name, std::initializer_list<double> values, double ret) const {
  const auto id = sve::find_call(name);
  if (!id) throw std::invalid_argument("no call " + std::string(name));
  sve::Call c = sve::make_call(*id);
  if (values.size() != c.args.size()) throw std::invalid_argument(std::string(name) + ": wrong argument count");
  size_t i = 0;
  for (double v : values) assign(c.args[i++], v);
  assign(c.ret, ret);
  return c;
}

void TraceBuilder::egl_setup(int width, int height, int depth_bits) {
  call("eglGetDisplay", {0}, kDisplay);
  call("eglInitialize", {kDisplay, 0, 0}, EGL_TRUE);

  sve::Call choose = make("eglChooseConfig", {kDisplay, 0, 0x1000, 1, 0x1100}, EGL_TRUE);
  choose.args[1].list = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                         EGL_DEPTH_SIZE, depth_bits, EGL_NONE};
  const uint64_t config = kConfig;
  const EGLint one = 1;
  choose.outputs = {block(0x1000, &config, sizeof config), block(0x1100, &one, sizeof one)};
  write(choose);

  sve::Call pbuffer = make("eglCreatePbufferSurface", {kDisplay, kConfig, 0}, kSurface);
  pbuffer.args[2].list = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
  pbuffer.surfaces = {{kSurface, static_cast<uint32_t>(width), static_cast<uint32_t>(height),
                       {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE,
                        depth_bits, EGL_STENCIL_SIZE, 0, EGL_NONE}}};
  write(pbuffer);

  sve::Call context = make("eglCreateContext", {kDisplay, kConfig, 0, 0}, kContext);
  context.args[3].list = {EGL_CONTEXT_CLIENT_VERSION, 1, EGL_NONE};
  write(context);
  call("eglMakeCurrent", {kDisplay, kSurface, kSurface, kContext}, EGL_TRUE);
}

void TraceBuilder::clear(float r, float g, float b, float a) {
  call("glClearColor", {r, g, b, a});
  call("glClear", {GL_COLOR_BUFFER_BIT});
}

void TraceBuilder::triangles(const std::vector<float>& xy, float r, float g, float b, float a) {
  call("glEnableClientState", {GL_VERTEX_ARRAY});
  call("glVertexPointer", {2, GL_FLOAT, 0, static_cast<double>(kArrayAddress)});
  call("glColor4f", {r, g, b, a});
  sve::Call draw = make("glDrawArrays", {GL_TRIANGLES, 0, static_cast<double>(xy.size() / 2)});
  draw.memory = {block(kArrayAddress, xy.data(), xy.size() * sizeof(float))};
  write(draw);
}

void TraceBuilder::swap(uint64_t frame) {
  sve::Call s = make("eglSwapBuffers", {kDisplay, kSurface}, EGL_TRUE);
  s.frame = frame;
  write(s);
}

}  // namespace replay_test
