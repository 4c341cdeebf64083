#pragma once
// libOSMesa loaded at the first OSMesa context (dlopen), not linked: OSMesa
// pulls in gallium and LLVM, whose load and relocation cost every csgc
// command ~0.3 s, rendering or not. GL entry points still come from
// OSMesaGetProcAddress, never from a libGL.
//
// glcorearb.h (via gl_binding.hpp) before osmesa.h, whose gl.h lacks the
// core-profile typedefs: include gl_binding.hpp first.
#include <GL/osmesa.h>

namespace csg::render::gl {

struct OsmesaLibrary {
  decltype(&OSMesaCreateContextAttribs) CreateContextAttribs = nullptr;
  decltype(&OSMesaDestroyContext) DestroyContext = nullptr;
  decltype(&OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&OSMesaGetProcAddress) GetProcAddress = nullptr;
};

// The process-wide library, loaded once (the handle is never closed: GL
// drivers do not survive being unloaded); throws GlError when it is absent.
const OsmesaLibrary& osmesa_library();

}  // namespace csg::render::gl
