#!/usr/bin/env python3
"""Generates the SVE call table from the one list of entry points.

Input: gles_api/entry_points.list (the names libGLESv1_CM.so.1 / libEGL.so.1
export, and the OES aliases eglGetProcAddress returns) and the Khronos headers
that declare them (parsed with gles_api/gen_entry_points.py's reader, so both
generators agree on names and prototypes). Output, in --out:

  sve/call_id.h         enum class CallId, one id per name (gl*, then egl*)
  sve/dispatch_table.h  struct GlesDispatch / EglDispatch: decltype(&::name) members
  sve/call_list.inc     X-macro list SVE_GL_CALL / SVE_GL_ALIAS / SVE_EGL_CALL
                        (name, return type, (typed parameters), (names)) for shims
  call_table.cpp        per call: name, return type, parameters with kinds
  dispatch.cpp          load_gles / load_egl / dispatch_entry
  invoke.cpp            invoke(): a typed call per entry point from a decoded Call
  pointer_extent.cpp    pointer_extent(): the size table below as code
  enum_names.cpp        GL and EGL enum value -> name, from the headers' #defines

What a pointer parameter refers to is call-specific knowledge that the headers
do not hold; it lives in POINTERS below, the only such table. The generator
fails when a pointer parameter has no entry, so a new entry point cannot be
traced without saying what its pointers mean.
"""
import argparse
import importlib.util
import pathlib
import re
import sys

# C type (without const / *) -> argument kind of a plain value.
VALUE_KINDS = {
    "GLenum": "Enum", "GLbitfield": "Bitfield", "GLboolean": "Boolean",
    "GLint": "Int", "GLshort": "Int", "GLbyte": "Int",
    "GLuint": "Uint", "GLubyte": "Uint", "GLushort": "Uint",
    "GLsizei": "Sizei", "GLintptr": "Intptr", "GLsizeiptr": "Sizeiptr",
    "GLfloat": "Float", "GLclampf": "Clampf", "GLfixed": "Fixed", "GLclampx": "Fixed",
    "EGLint": "Int", "EGLenum": "Enum", "EGLBoolean": "Boolean", "EGLAttrib": "Intptr",
    "EGLTime": "Time",
    "EGLDisplay": "Display", "EGLConfig": "Config", "EGLSurface": "Surface",
    "EGLContext": "Context", "EGLClientBuffer": "ClientBuffer", "EGLImage": "Image",
    "EGLSync": "Sync", "EGLNativeDisplayType": "NativeDisplay",
    "EGLNativeWindowType": "NativeWindow", "EGLNativePixmapType": "NativePixmap",
    "__eglMustCastToProperFunctionPointerType": "FunctionPointer", "void": "Void",
}
# EGL 1.5 passes native objects as plain void*; the parameter name says which.
NATIVE_BY_NAME = {"native_display": "NativeDisplay", "native_window": "NativeWindow",
                  "native_pixmap": "NativePixmap"}

# What each pointer parameter refers to: a C++ expression of type
# PointerExtent over the call's parameters (bound by name, enums and unsigned
# as uint32_t, signed as int64_t, pointers as their traced uint64_t address)
# and `state` (GlState). Helpers (pointer_extent.cpp): input(bytes),
# output(bytes), as_size(count), array_or_offset(state), index_extent(count, type, state),
# setter_count(pname), get_count(pname, state), image_bytes(w, h, fmt, type, align).
# An alias (glFooOES = glFoo) uses its core function's entry.
F = 4  # sizeof GLfloat / GLfixed / GLint / GLuint / EGLint
POINTERS = {
    "glLoadMatrixf": {"m": f"input(16 * {F})"},
    "glLoadMatrixx": {"m": f"input(16 * {F})"},
    "glMultMatrixf": {"m": f"input(16 * {F})"},
    "glMultMatrixx": {"m": f"input(16 * {F})"},
    "glClipPlanef": {"eqn": f"input(4 * {F})"},
    "glClipPlanex": {"equation": f"input(4 * {F})"},
    "glGetClipPlanef": {"equation": f"output(4 * {F})"},
    "glGetClipPlanex": {"equation": f"output(4 * {F})"},
    "glLightfv": {"params": f"input(setter_count(pname) * {F})"},
    "glLightxv": {"params": f"input(setter_count(pname) * {F})"},
    "glLightModelfv": {"params": f"input(setter_count(pname) * {F})"},
    "glLightModelxv": {"param": f"input(setter_count(pname) * {F})"},
    "glMaterialfv": {"params": f"input(setter_count(pname) * {F})"},
    "glMaterialxv": {"param": f"input(setter_count(pname) * {F})"},
    "glFogfv": {"params": f"input(setter_count(pname) * {F})"},
    "glFogxv": {"param": f"input(setter_count(pname) * {F})"},
    "glTexEnvfv": {"params": f"input(setter_count(pname) * {F})"},
    "glTexEnviv": {"params": f"input(setter_count(pname) * {F})"},
    "glTexEnvxv": {"params": f"input(setter_count(pname) * {F})"},
    "glTexParameterfv": {"params": f"input(setter_count(pname) * {F})"},
    "glTexParameteriv": {"params": f"input(setter_count(pname) * {F})"},
    "glTexParameterxv": {"params": f"input(setter_count(pname) * {F})"},
    "glPointParameterfv": {"params": f"input(setter_count(pname) * {F})"},
    "glPointParameterxv": {"params": f"input(setter_count(pname) * {F})"},
    "glTexGenfvOES": {"params": f"input(setter_count(pname) * {F})"},
    "glTexGenivOES": {"params": f"input(setter_count(pname) * {F})"},
    "glTexGenxvOES": {"params": f"input(setter_count(pname) * {F})"},
    "glGetLightfv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetLightxv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetMaterialfv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetMaterialxv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexEnvfv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexEnviv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexEnvxv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexParameterfv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexParameteriv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexParameterxv": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexGenfvOES": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexGenivOES": {"params": f"output(setter_count(pname) * {F})"},
    "glGetTexGenxvOES": {"params": f"output(setter_count(pname) * {F})"},
    "glGetBooleanv": {"data": "output(get_count(pname, state) * 1)"},
    "glGetFixedv": {"params": f"output(get_count(pname, state) * {F})"},
    "glGetFloatv": {"data": f"output(get_count(pname, state) * {F})"},
    "glGetIntegerv": {"data": f"output(get_count(pname, state) * {F})"},
    "glGetBufferParameteriv": {"params": f"output({F})"},
    "glGetRenderbufferParameterivOES": {"params": f"output({F})"},
    "glGetFramebufferAttachmentParameterivOES": {"params": f"output({F})"},
    "glGetPointerv": {"params": "output(sizeof(void*))"},
    "glQueryMatrixxOES": {"mantissa": f"output(16 * {F})", "exponent": f"output(16 * {F})"},
    "glDrawTexfvOES": {"coords": f"input(5 * {F})"},
    "glDrawTexivOES": {"coords": f"input(5 * {F})"},
    "glDrawTexxvOES": {"coords": f"input(5 * {F})"},
    "glDrawTexsvOES": {"coords": "input(5 * 2)"},
    "glGenTextures": {"textures": f"output(as_size(n) * {F})"},
    "glGenBuffers": {"buffers": f"output(as_size(n) * {F})"},
    "glGenFramebuffersOES": {"framebuffers": f"output(as_size(n) * {F})"},
    "glGenRenderbuffersOES": {"renderbuffers": f"output(as_size(n) * {F})"},
    "glDeleteTextures": {"textures": f"input(as_size(n) * {F})"},
    "glDeleteBuffers": {"buffers": f"input(as_size(n) * {F})"},
    "glDeleteFramebuffersOES": {"framebuffers": f"input(as_size(n) * {F})"},
    "glDeleteRenderbuffersOES": {"renderbuffers": f"input(as_size(n) * {F})"},
    "glTexImage2D": {"pixels": "input(image_bytes(width, height, format, type, state.integer(GL_UNPACK_ALIGNMENT)))"},
    "glTexSubImage2D": {"pixels": "input(image_bytes(width, height, format, type, state.integer(GL_UNPACK_ALIGNMENT)))"},
    "glReadPixels": {"pixels": "output(image_bytes(width, height, format, type, state.integer(GL_PACK_ALIGNMENT)))"},
    "glCompressedTexImage2D": {"data": "input(as_size(imageSize))"},
    "glCompressedTexSubImage2D": {"data": "input(as_size(imageSize))"},
    "glBufferData": {"data": "input(as_size(size))"},
    "glBufferSubData": {"data": "input(as_size(size))"},
    "glDrawElements": {"indices": "index_extent(count, type, state)"},
    "glVertexPointer": {"pointer": "array_or_offset(state)"},
    "glColorPointer": {"pointer": "array_or_offset(state)"},
    "glNormalPointer": {"pointer": "array_or_offset(state)"},
    "glTexCoordPointer": {"pointer": "array_or_offset(state)"},
    "glPointSizePointerOES": {"pointer": "array_or_offset(state)"},
    "glMatrixIndexPointerOES": {"pointer": "array_or_offset(state)"},
    "glWeightPointerOES": {"pointer": "array_or_offset(state)"},
    "eglChooseConfig": {"configs": "output(as_size(config_size) * sizeof(EGLConfig))", "num_config": f"output({F})"},
    "eglGetConfigs": {"configs": "output(as_size(config_size) * sizeof(EGLConfig))", "num_config": f"output({F})"},
    "eglInitialize": {"major": f"output({F})", "minor": f"output({F})"},
    "eglGetConfigAttrib": {"value": f"output({F})"},
    "eglQuerySurface": {"value": f"output({F})"},
    "eglQueryContext": {"value": f"output({F})"},
    "eglGetSyncAttrib": {"value": "output(sizeof(EGLAttrib))"},
    "eglQueryFrameStatsEMDAVID": {"stats": "output(sizeof(EGLFrameStatsEMDAVID))"},
}

# The gl*Pointer calls: which client array each sets, and its element layout
# (parameter names, or a constant when the call has none).
CLIENT_ARRAYS = {
    "glVertexPointer": ("GL_VERTEX_ARRAY", "size", "type", "stride"),
    "glColorPointer": ("GL_COLOR_ARRAY", "size", "type", "stride"),
    "glNormalPointer": ("GL_NORMAL_ARRAY", "3", "type", "stride"),
    "glTexCoordPointer": ("GL_TEXTURE_COORD_ARRAY", "size", "type", "stride"),
    "glPointSizePointerOES": ("GL_POINT_SIZE_ARRAY_OES", "1", "type", "stride"),
    "glMatrixIndexPointerOES": ("GL_MATRIX_INDEX_ARRAY_OES", "size", "type", "stride"),
    "glWeightPointerOES": ("GL_WEIGHT_ARRAY_OES", "size", "type", "stride"),
}

# Enum parameters whose values 0 and 1 have a meaning other than
# GL_FALSE/GL_TRUE (which the headers define first): printed by this group.
ENUM_GROUPS = {
    ("glDrawArrays", "mode"): "primitive", ("glDrawElements", "mode"): "primitive",
    ("glBlendFunc", "sfactor"): "blend", ("glBlendFunc", "dfactor"): "blend",
    ("glBlendFuncSeparateOES", "srcRGB"): "blend", ("glBlendFuncSeparateOES", "dstRGB"): "blend",
    ("glBlendFuncSeparateOES", "srcAlpha"): "blend", ("glBlendFuncSeparateOES", "dstAlpha"): "blend",
    ("glGetError", ""): "error",  # its return value
}
# EGLint parameters that take an EGL enum (printed by name).
EGL_ENUM_INTS = {"attribute", "name", "readdraw", "engine", "buffer"}


def load_entry_point_reader(list_path):
    """gles_api/gen_entry_points.py's list and prototype readers (one parser)."""
    script = list_path.parent / "gen_entry_points.py"
    spec = importlib.util.spec_from_file_location("gen_entry_points", script)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def split_param(func, text):
    """'const GLfloat *params' -> ('const GLfloat *', 'params', base type, pointer depth, const)."""
    text = " ".join(text.split())
    m = re.fullmatch(r"(.*?)(\w+)", text)
    if not m:
        sys.exit(f"{func}: cannot parse parameter '{text}'")
    ctype, name = m.group(1).strip(), m.group(2)
    depth = ctype.count("*")
    is_const = ctype.startswith("const ")
    base = ctype.replace("const ", "").replace("*", "").strip()
    ctype = re.sub(r"\s*\*", " *", ctype).replace("* *", "**")
    return ctype, name, base, depth, is_const


def param_kind(func, name, base, depth, is_const):
    if depth == 0:
        if base not in VALUE_KINDS:
            sys.exit(f"{func}: parameter '{name}' has type {base}, which gen_calls.py does not know")
        return VALUE_KINDS[base]
    if name in NATIVE_BY_NAME and base == "void":
        return NATIVE_BY_NAME[name]
    if name == "attrib_list" and base in ("EGLint", "EGLAttrib"):
        return "AttribList"
    if is_const and base == "char":
        return "String"
    return "ConstPointer" if is_const and depth == 1 else "OutPointer"


def return_kind(func, ret):
    ret = " ".join(ret.split())
    if ret in ("const GLubyte *", "const char *"):
        return "String"
    if ret not in VALUE_KINDS:
        sys.exit(f"{func}: return type {ret} is not known to gen_calls.py")
    return VALUE_KINDS[ret]


class Func:
    def __init__(self, name, ret, params_text, alias_of):
        self.name, self.alias_of = name, alias_of
        self.egl = name.startswith("egl")
        self.ret = " ".join(ret.split())
        self.ret_kind = return_kind(name, self.ret)
        self.params = []
        if params_text.strip() not in ("", "void"):
            for p in params_text.split(","):
                ctype, pname, base, depth, is_const = split_param(name, p)
                self.params.append((pname, ctype, param_kind(name, pname, base, depth, is_const), base))


def read_enums(headers, prefix):
    """[(name, value)] of the #defines with `prefix`, in header order."""
    out, seen = [], set()
    pattern = re.compile(rf"^#define\s+({prefix}\w+)\s+(0x[0-9A-Fa-f]+|\d+)[uU]?\s*$", re.M)
    for h in headers:
        for m in pattern.finditer(pathlib.Path(h).read_text()):
            if m.group(1) not in seen:
                seen.add(m.group(1))
                out.append((m.group(1), int(m.group(2), 0)))
    return out


def cxx_value_binding(pname, kind, base):
    if kind in ("Int", "Sizei", "Intptr", "Sizeiptr", "Fixed"):
        return f"const int64_t {pname} = call.args[{{i}}].i;"
    if kind in ("Float", "Clampf"):
        return f"const float {pname} = call.args[{{i}}].f;"
    if kind in ("String", "AttribList"):
        return None
    return f"const uint64_t {pname} = call.args[{{i}}].u;"


def gen_pointer_extent(funcs, by_name):
    cases = []
    for f in funcs:
        # An alias shares its core function's entry; its header may name the
        # parameters differently, so they are bound by position under the core names.
        core = by_name[f.alias_of] if f.alias_of else f
        names = [p[0] for p in core.params]
        table = POINTERS.get(core.name)
        pointer_params = [i for i, p in enumerate(f.params) if p[2] in ("ConstPointer", "OutPointer")]
        if not pointer_params:
            if table:
                sys.exit(f"gen_calls.py: POINTERS names {f.name}, which has no pointer parameter")
            continue
        if table is None:
            sys.exit(f"gen_calls.py: {f.name} has pointer parameters {[f.params[i][0] for i in pointer_params]}"
                     " but no POINTERS entry saying what they refer to")
        for i in pointer_params:
            if names[i] not in table:
                sys.exit(f"gen_calls.py: POINTERS[{core.name}] lacks parameter '{names[i]}'")
        used = " ".join(table.values())
        binds = []
        for i, (_pname, _ctype, kind, base) in enumerate(f.params):
            if re.search(rf"\b{names[i]}\b", used):
                b = cxx_value_binding(names[i], kind, base)
                if b:
                    binds.append("      " + b.replace("{i}", str(i)))
        body = "\n".join(binds)
        branches = "".join(f"      if (param == {i}) return finish(call, param, {table[names[i]]});\n"
                           for i in pointer_params)
        cases.append(f"    case CallId::{f.name}: {{\n{body}\n{branches}      break;\n    }}\n")
    return "".join(cases)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--list", required=True, type=pathlib.Path, help="gles_api/entry_points.list")
    ap.add_argument("--out", required=True, type=pathlib.Path)
    ap.add_argument("--gl-headers", nargs="+", required=True, help="GLES/gl.h GLES/glext.h")
    ap.add_argument("--egl-headers", nargs="+", required=True, help="EGL/egl.h EGL/eglext.h EGL/eglext_emdavid.h")
    args = ap.parse_args()

    reader = load_entry_point_reader(args.list)
    names, aliases = reader.read_list(args.list)
    protos = reader.read_prototypes(args.gl_headers + args.egl_headers)
    missing = [n for n in names + list(aliases) if n not in protos]
    if missing:
        sys.exit(f"{args.list}: not declared by the headers: {', '.join(missing)}")
    gl = sorted([n for n in names if n.startswith("gl")] + list(aliases))
    egl = sorted(n for n in names if n.startswith("egl"))
    funcs = [Func(n, protos[n][0], protos[n][1], aliases.get(n, "")) for n in gl + egl]
    by_name = {f.name: f for f in funcs}
    for name in list(POINTERS) + list(CLIENT_ARRAYS) + [n for n, _p in ENUM_GROUPS]:
        if name not in by_name:
            sys.exit(f"gen_calls.py: the tables name {name}, which is not in {args.list}")

    out = args.out
    (out / "sve").mkdir(parents=True, exist_ok=True)
    banner = f"// Generated by sve/trace/gen_calls.py from {args.list.name}; do not edit.\n"
    includes = ("#ifndef GL_GLEXT_PROTOTYPES\n#define GL_GLEXT_PROTOTYPES 1\n#endif\n"
                "#ifndef EGL_EGLEXT_PROTOTYPES\n#define EGL_EGLEXT_PROTOTYPES 1\n#endif\n"
                "#include <GLES/gl.h>\n#include <GLES/glext.h>\n#include <EGL/egl.h>\n"
                "#include <EGL/eglext.h>\n#include <EGL/eglext_emdavid.h>\n")

    ids = "".join(f"  {f.name},\n" for f in funcs)
    write(out / "sve/call_id.h", f"""{banner}#pragma once

#include <cstddef>
#include <cstdint>

namespace sve {{

enum class CallId : uint16_t {{
{ids}}};

inline constexpr std::size_t kCallCount = {len(funcs)};

}}  // namespace sve
""")

    def members(fs):
        return "".join(f"  decltype(&::{f.name}) {f.name} = nullptr;\n" for f in fs)
    write(out / "sve/dispatch_table.h", f"""{banner}#pragma once

{includes}
namespace sve {{

struct GlesDispatch {{
{members(f for f in funcs if not f.egl)}}};

struct EglDispatch {{
{members(f for f in funcs if f.egl)}}};

}}  // namespace sve
""")

    def x_line(macro, f):
        typed = ", ".join(f"{c} {n}".replace("* ", "*") for n, c, _k, _b in f.params) or "void"
        call = ", ".join(n for n, *_ in f.params)
        extra = f", {f.alias_of}" if macro == "SVE_GL_ALIAS" else ""
        return f"{macro}({f.name}, {f.ret}, ({typed}), ({call}){extra})\n"
    xl = "".join(x_line("SVE_EGL_CALL" if f.egl else ("SVE_GL_ALIAS" if f.alias_of else "SVE_GL_CALL"), f)
                 for f in funcs)
    write(out / "sve/call_list.inc", f"""{banner}// Define SVE_GL_CALL(name, ret, (params), (args)), SVE_EGL_CALL(...) and
// optionally SVE_GL_ALIAS(name, ret, (params), (args), core) before including.
#ifndef SVE_GL_ALIAS
#define SVE_GL_ALIAS(name, ret, params, args, core)
#endif
{xl}#undef SVE_GL_ALIAS
""")

    params_arrays, infos = [], []
    for f in funcs:
        if f.params:
            rows = "".join(f'    {{"{n}", "{c}", ArgKind::{k}}},\n' for n, c, k, _b in f.params)
            params_arrays.append(f"constexpr ParamInfo k_{f.name}[] = {{\n{rows}}};\n")
            span = f"k_{f.name}"
        else:
            span = "{}"
        infos.append(f'    {{CallId::{f.name}, "{f.name}", "{f.ret}", ArgKind::{f.ret_kind}, '
                     f'{span}, {"true" if f.egl else "false"}, "{f.alias_of}"}},\n')
    write(out / "call_table.cpp", f"""{banner}#include "sve/call.h"

namespace sve {{
namespace {{

{"".join(params_arrays)}
}}  // namespace

extern const CallInfo kCallTable[kCallCount];
const CallInfo kCallTable[kCallCount] = {{
{"".join(infos)}}};

}}  // namespace sve
""")

    def loads(fs):
        return "".join(f'  load(d.{f.name}, "{f.name}", resolve, ctx, missing);\n' for f in fs)

    def entries(fs):
        return "".join(f"    case CallId::{f.name}: return reinterpret_cast<void*>(d.{f.name});\n" for f in fs)
    write(out / "dispatch.cpp", f"""{banner}#include "sve/dispatch.h"

namespace sve {{

namespace {{
template <typename Fn>
void load(Fn& member, const char* name, Resolver resolve, void* ctx, std::vector<std::string>* missing) {{
  void* p = resolve(name, ctx);
  if (!p && missing) missing->emplace_back(name);
  member = reinterpret_cast<Fn>(p);
}}
}}  // namespace

GlesDispatch load_gles(Resolver resolve, void* ctx, std::vector<std::string>* missing) {{
  GlesDispatch d;
{loads(f for f in funcs if not f.egl)}  return d;
}}

EglDispatch load_egl(Resolver resolve, void* ctx, std::vector<std::string>* missing) {{
  EglDispatch d;
{loads(f for f in funcs if f.egl)}  return d;
}}

void* dispatch_entry(const GlesDispatch& d, CallId id) {{
  switch (id) {{
{entries(f for f in funcs if not f.egl)}    default: return nullptr;
  }}
}}

void* dispatch_entry(const EglDispatch& d, CallId id) {{
  switch (id) {{
{entries(f for f in funcs if f.egl)}    default: return nullptr;
  }}
}}

}}  // namespace sve
""")

    def invoke_case(f):
        table = "d"
        prep, argv = [], []
        for i, (pname, ctype, kind, base) in enumerate(f.params):
            t = f"std::tuple_element_t<{i}, Params_{f.name}>"
            if kind in ("ConstPointer", "OutPointer"):
                argv.append(f"static_cast<{t}>(r.pointer(call, {i}))")
            elif kind == "String":
                argv.append(f"string_arg(call.args[{i}])")
            elif kind == "AttribList":
                prep.append(f"    const auto list{i} = attrib_list<{base}>(call.args[{i}]);")
                argv.append(f"(call.args[{i}].null ? nullptr : list{i}.data())")
            elif kind in HANDLE_KINDS:
                argv.append(f"from_handle<{t}>(r.handle(ArgKind::{kind}, call.args[{i}].u))")
            else:
                argv.append(f"from_arg<{t}>(call.args[{i}])")
        callexpr = f"{table}.{f.name}({', '.join(argv)})"
        body = "\n".join(prep)
        if f.ret_kind == "Void":
            tail = f"    {callexpr};\n    return Arg{{}};"
        else:
            tail = f"    return to_arg(ArgKind::{f.ret_kind}, {callexpr});"
        using = f"    using Params_{f.name} [[maybe_unused]] = params_of<decltype(&::{f.name})>;\n" if f.params else ""
        return (f"  case CallId::{f.name}: {{\n{using}"
                f"    need({table}.{f.name}, call);\n{body + chr(10) if body else ''}{tail}\n  }}\n")

    gl_cases = "".join(invoke_case(f) for f in funcs if not f.egl)
    egl_cases = "".join(invoke_case(f) for f in funcs if f.egl)
    write(out / "invoke.cpp", f"""{banner}#include "invoke_support.h"

namespace sve {{

Arg invoke(const GlesDispatch& d, const Call& call, ArgResolver& r) {{
  check_args(call, false);
  switch (call.id) {{
{gl_cases}  default: break;
  }}
  throw InvokeError(invoke_wrong_api(call));
}}

Arg invoke(const EglDispatch& d, const Call& call, ArgResolver& r) {{
  check_args(call, true);
  switch (call.id) {{
{egl_cases}  default: break;
  }}
  throw InvokeError(invoke_wrong_api(call));
}}

}}  // namespace sve
""")

    arrays = []
    for name, (array, size, type_, stride) in CLIENT_ARRAYS.items():
        f = by_name[name]
        idx = {p[0]: i for i, p in enumerate(f.params)}
        ptr = idx["pointer"]
        sz = f"static_cast<int32_t>(call.args[{idx[size]}].i)" if size in idx else size
        arrays.append(f"    case CallId::{name}: return ClientArrayCall{{{array}, {sz}, "
                      f"static_cast<uint32_t>(call.args[{idx[type_]}].u), "
                      f"static_cast<int32_t>(call.args[{idx[stride]}].i), call.args[{ptr}].u, {ptr}}};\n")
    write(out / "pointer_extent.cpp", f"""{banner}#include "pointer_extent_support.h"

namespace sve {{

PointerExtent pointer_extent(const Call& call, std::size_t param, const GlState& state) {{
  check_pointer_param(call, param);
  switch (call.id) {{
{gen_pointer_extent(funcs, by_name)}    default: break;
  }}
  throw std::logic_error("pointer_extent: no table entry for " + std::string(call_info(call.id).name));
}}

std::optional<ClientArrayCall> client_array(const Call& call) {{
  switch (call.id) {{
{"".join(arrays)}    default: return std::nullopt;
  }}
}}

bool is_client_array_call(CallId id) {{
  switch (id) {{
{"".join(f"    case CallId::{n}:{chr(10)}" for n in CLIENT_ARRAYS)}      return true;
    default: return false;
  }}
}}

}}  // namespace sve
""")

    gl_enums = read_enums(args.gl_headers, "GL_")
    egl_enums = read_enums(args.egl_headers, "EGL_")
    write(out / "enum_names.cpp", f"""{banner}#include "enum_tables.h"

namespace sve::enums {{

{enum_table("kGl", gl_enums)}
{enum_table("kGlBits", gl_enums, bits=True)}
{enum_table("kEgl", egl_enums)}
{group_tables(gl_enums)}
{param_groups(funcs)}
}}  // namespace sve::enums
""")


HANDLE_KINDS = {"Display", "Config", "Surface", "Context", "ClientBuffer", "Image", "Sync",
                "NativeDisplay", "NativeWindow", "NativePixmap"}


SUFFIX = re.compile(r"_(OES|EXT|KHR|IMG|ARB|NV|AMD|APPLE|QCOM|ANGLE|MESA|ARM|EMDAVID)$")
NOT_A_VALUE = re.compile(r"_BIT\d*(_[A-Z]+)?$|^GL_VERSION_|^EGL_VERSION_")


def enum_table(var, enums, bits=False):
    """Sorted (value, name) rows. A value's name is the first core name the
    headers define for it, else the first extension name. Bit masks only in
    the bits table; 0 and 1 in neither (they print through ENUM_GROUPS)."""
    chosen = {}
    for name, value in enums:
        if bits != bool(re.search(r"_BIT$", name)) or (not bits and NOT_A_VALUE.search(name)):
            continue
        if value < 2 or value > 0xFFFFFFFF:
            continue
        if value not in chosen or (SUFFIX.search(chosen[value]) and not SUFFIX.search(name)):
            chosen[value] = name
    rows = "".join(f'    {{0x{v:X}u, "{n}"}},\n' for v, n in sorted(chosen.items()))
    return f"const EnumName {var}[] = {{\n{rows}}};\nconst std::size_t {var}Count = std::size({var});\n"


def group_tables(gl_enums):
    values = dict((n, v) for n, v in reversed(gl_enums))
    groups = {"primitive": ["GL_POINTS", "GL_LINES", "GL_LINE_LOOP", "GL_LINE_STRIP", "GL_TRIANGLES",
                            "GL_TRIANGLE_STRIP", "GL_TRIANGLE_FAN"],
              "blend": ["GL_ZERO", "GL_ONE"], "error": ["GL_NO_ERROR"]}
    out = []
    for g, names in groups.items():
        rows = "".join(f'    {{0x{values[n]:X}u, "{n}"}},\n' for n in names)
        out.append(f"const EnumName kGroup_{g}[] = {{\n{rows}}};\n")
    rows = "".join(f'    {{"{g}", kGroup_{g}, std::size(kGroup_{g})}},\n' for g in groups)
    out.append(f"const EnumGroup kGroups[] = {{\n{rows}}};\nconst std::size_t kGroupsCount = std::size(kGroups);\n")
    return "".join(out)


def param_groups(funcs):
    rows = []
    for f in funcs:
        for i, (pname, _c, kind, _b) in enumerate(f.params):
            group = ENUM_GROUPS.get((f.name, pname)) or ENUM_GROUPS.get((f.alias_of, pname))
            if group:
                rows.append(f'    {{CallId::{f.name}, {i}, "{group}"}},\n')
            elif f.egl and kind == "Int" and pname in EGL_ENUM_INTS:
                rows.append(f'    {{CallId::{f.name}, {i}, "egl"}},\n')
        group = ENUM_GROUPS.get((f.name, ""))
        if group:
            rows.append(f'    {{CallId::{f.name}, kReturnParam, "{group}"}},\n')
    return (f"const ParamGroup kParamGroups[] = {{\n{''.join(rows)}}};\n"
            f"const std::size_t kParamGroupsCount = std::size(kParamGroups);\n")


def write(path, text):
    if not path.exists() or path.read_text() != text:
        path.write_text(text)


if __name__ == "__main__":
    main()
