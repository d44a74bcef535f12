// Typed function tables of the GLES 1.1 and EGL entry points, one member per
// name in gles_api/entry_points.list (OES aliases included), filled from a
// resolver (dlsym on a dlopened library, eglGetProcAddress, or an in-process
// implementation). The member lists are generated (sve/dispatch_table.h).
#pragma once

#include <string>
#include <vector>

#include "sve/call_id.h"
#include "sve/dispatch_table.h"  // generated: struct GlesDispatch, struct EglDispatch

namespace sve {

// Returns the address of `name` or nullptr; `ctx` is passed through.
using Resolver = void* (*)(const char* name, void* ctx);

// Fill every member through `resolve`. Names it cannot resolve are left null
// and appended to *missing when given (a caller decides which it needs).
GlesDispatch load_gles(Resolver resolve, void* ctx, std::vector<std::string>* missing = nullptr);
EglDispatch load_egl(Resolver resolve, void* ctx, std::vector<std::string>* missing = nullptr);

// The member of `table` for `id` as an untyped address (nullptr if unset or
// `id` belongs to the other API): lets a caller check a call can be invoked.
void* dispatch_entry(const GlesDispatch& table, CallId id);
void* dispatch_entry(const EglDispatch& table, CallId id);

}  // namespace sve
