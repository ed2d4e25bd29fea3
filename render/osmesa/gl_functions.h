// Internal to the OSMesa backend: the table of every OpenGL entry point it
// calls. Each is taken from OSMesaGetProcAddress, never from the dynamic
// linker, so a libGL loaded in the same process (VTK's) cannot capture them.
// Types are spelled without GL/gl.h (GLenum = unsigned int, GLsizei = int,
// GLboolean = unsigned char, GLbitfield = unsigned int).
#pragma once

namespace gengrasp::render::osmesa_internal {

// X(return type, name without the "gl" prefix, parameter list)
#define GENGRASP_GL_FUNCTIONS(X)                                                 \
  X(void, Viewport, (int, int, int, int))                                        \
  X(void, ClearColor, (float, float, float, float))                              \
  X(void, Clear, (unsigned int))                                                 \
  X(void, Enable, (unsigned int))                                                \
  X(void, Disable, (unsigned int))                                               \
  X(void, DepthFunc, (unsigned int))                                             \
  X(void, DepthMask, (unsigned char))                                            \
  X(void, BlendFunc, (unsigned int, unsigned int))                               \
  X(void, MatrixMode, (unsigned int))                                            \
  X(void, LoadMatrixd, (const double*))                                          \
  X(void, LoadIdentity, ())                                                      \
  X(void, Lightfv, (unsigned int, unsigned int, const float*))                   \
  X(void, LightModelfv, (unsigned int, const float*))                            \
  X(void, LightModeli, (unsigned int, int))                                      \
  X(void, ColorMaterial, (unsigned int, unsigned int))                           \
  X(void, Materialfv, (unsigned int, unsigned int, const float*))                \
  X(void, ShadeModel, (unsigned int))                                            \
  X(void, Hint, (unsigned int, unsigned int))                                    \
  X(void, EnableClientState, (unsigned int))                                     \
  X(void, DisableClientState, (unsigned int))                                    \
  X(void, VertexPointer, (int, unsigned int, int, const void*))                  \
  X(void, NormalPointer, (unsigned int, int, const void*))                       \
  X(void, ColorPointer, (int, unsigned int, int, const void*))                   \
  X(void, DrawArrays, (unsigned int, int, int))                                  \
  X(void, DrawElements, (unsigned int, int, unsigned int, const void*))          \
  X(void, PointSize, (float))                                                    \
  X(void, LineWidth, (float))                                                    \
  X(void, Finish, ())                                                            \
  X(unsigned int, GetError, ())                                                  \
  X(const unsigned char*, GetString, (unsigned int))

struct GlFunctions {
#define GENGRASP_GL_DECLARE(ret, name, params) ret(*name) params = nullptr;
  GENGRASP_GL_FUNCTIONS(GENGRASP_GL_DECLARE)
#undef GENGRASP_GL_DECLARE
};

}  // namespace gengrasp::render::osmesa_internal
