#pragma once
// A tiny GL loader: pointers for exactly the GL calls this renderer makes,
// all fetched through a context's GetProcAddress. Nothing here links libGL:
// a binary holding both libGL and libOSMesa binds plain gl* calls to
// whichever comes first, and with libGL first they silently do nothing.
#include <GL/glcorearb.h>

#include <string>

namespace csg::render::gl {

#define CSG_GL_FUNCTIONS(X)                                             \
  X(PFNGLGETSTRINGPROC, GetString)                                      \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                                  \
  X(PFNGLGETERRORPROC, GetError)                                        \
  X(PFNGLVIEWPORTPROC, Viewport)                                        \
  X(PFNGLSCISSORPROC, Scissor)                                          \
  X(PFNGLENABLEPROC, Enable)                                            \
  X(PFNGLDISABLEPROC, Disable)                                          \
  X(PFNGLFINISHPROC, Finish)                                            \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                    \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                    \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                                  \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                          \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                    \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                          \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)          \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)            \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                                  \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                              \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                        \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)                  \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                        \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)                  \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                          \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                    \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                          \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                                    \
  X(PFNGLCREATESHADERPROC, CreateShader)                                \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                                \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                              \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                                  \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                        \
  X(PFNGLDELETESHADERPROC, DeleteShader)                                \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                              \
  X(PFNGLATTACHSHADERPROC, AttachShader)                                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                                  \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                                \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                      \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                              \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                    \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                    \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                      \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                      \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                      \
  X(PFNGLUNIFORM3FPROC, Uniform3f)

// Members are named without the gl prefix: gl.GetString(GL_RENDERER).
struct GlFunctions {
#define CSG_GL_MEMBER(type, name) type name = nullptr;
  CSG_GL_FUNCTIONS(CSG_GL_MEMBER)
#undef CSG_GL_MEMBER
};

using GlProc = void (*)();
using GlProcLoader = GlProc (*)(const char* name);

// Fills every pointer from `loader` (with the context current). false, with
// the missing names in `error`, when any entry point is absent.
bool load_gl_functions(GlFunctions& gl, GlProcLoader loader, std::string* error);

}  // namespace csg::render::gl
