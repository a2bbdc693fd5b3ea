// The OpenGL 3.3 core functions the renderer uses, loaded at run time through the backend's
// GetProcAddress (OSMesaGetProcAddress offscreen, glfwGetProcAddress in a window), so one renderer
// serves both backends without linking libGL's dispatch directly.
#pragma once

#include <string>

#define GL_GLEXT_PROTOTYPES 0
#include <GL/glcorearb.h>

namespace avalon {
/// Returns the address of an OpenGL entry point by name, or null; valid for the current context.
using GlProcLoader = void* (*)(const char* name);
}  // namespace avalon

namespace avalon::internal {

// X(type, member, "glName") for each entry point.
#define AVALON_GL_FUNCTIONS(X)                                                              \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture, "glActiveTexture")                               \
  X(PFNGLATTACHSHADERPROC, AttachShader, "glAttachShader")                                  \
  X(PFNGLBINDBUFFERPROC, BindBuffer, "glBindBuffer")                                        \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer, "glBindFramebuffer")                         \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer, "glBindRenderbuffer")                      \
  X(PFNGLBINDTEXTUREPROC, BindTexture, "glBindTexture")                                     \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray, "glBindVertexArray")                         \
  X(PFNGLBLENDEQUATIONPROC, BlendEquation, "glBlendEquation")                               \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate, "glBlendFuncSeparate")                   \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer, "glBlitFramebuffer")                         \
  X(PFNGLBUFFERDATAPROC, BufferData, "glBufferData")                                        \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus, "glCheckFramebufferStatus")    \
  X(PFNGLCLEARPROC, Clear, "glClear")                                                       \
  X(PFNGLCLEARCOLORPROC, ClearColor, "glClearColor")                                        \
  X(PFNGLCOMPILESHADERPROC, CompileShader, "glCompileShader")                               \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram, "glCreateProgram")                               \
  X(PFNGLCREATESHADERPROC, CreateShader, "glCreateShader")                                  \
  X(PFNGLCULLFACEPROC, CullFace, "glCullFace")                                              \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers, "glDeleteBuffers")                               \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers, "glDeleteFramebuffers")                \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram, "glDeleteProgram")                               \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers, "glDeleteRenderbuffers")             \
  X(PFNGLDELETESHADERPROC, DeleteShader, "glDeleteShader")                                  \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures, "glDeleteTextures")                            \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays, "glDeleteVertexArrays")                \
  X(PFNGLDEPTHFUNCPROC, DepthFunc, "glDepthFunc")                                           \
  X(PFNGLDEPTHMASKPROC, DepthMask, "glDepthMask")                                           \
  X(PFNGLDISABLEPROC, Disable, "glDisable")                                                 \
  X(PFNGLDRAWARRAYSPROC, DrawArrays, "glDrawArrays")                                        \
  X(PFNGLDRAWELEMENTSPROC, DrawElements, "glDrawElements")                                  \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced, "glDrawElementsInstanced")       \
  X(PFNGLENABLEPROC, Enable, "glEnable")                                                    \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray, "glEnableVertexAttribArray") \
  X(PFNGLFINISHPROC, Finish, "glFinish")                                                    \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer, "glFramebufferRenderbuffer") \
  X(PFNGLGENBUFFERSPROC, GenBuffers, "glGenBuffers")                                        \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers, "glGenFramebuffers")                         \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers, "glGenRenderbuffers")                      \
  X(PFNGLGENTEXTURESPROC, GenTextures, "glGenTextures")                                     \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays, "glGenVertexArrays")                         \
  X(PFNGLGETERRORPROC, GetError, "glGetError")                                              \
  X(PFNGLGETINTEGERVPROC, GetIntegerv, "glGetIntegerv")                                     \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog, "glGetProgramInfoLog")                   \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv, "glGetProgramiv")                                  \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog, "glGetShaderInfoLog")                      \
  X(PFNGLGETSHADERIVPROC, GetShaderiv, "glGetShaderiv")                                     \
  X(PFNGLGETSTRINGPROC, GetString, "glGetString")                                           \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation, "glGetUniformLocation")                \
  X(PFNGLLINKPROGRAMPROC, LinkProgram, "glLinkProgram")                                     \
  X(PFNGLPIXELSTOREIPROC, PixelStorei, "glPixelStorei")                                     \
  X(PFNGLREADBUFFERPROC, ReadBuffer, "glReadBuffer")                                        \
  X(PFNGLREADPIXELSPROC, ReadPixels, "glReadPixels")                                        \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample,                \
    "glRenderbufferStorageMultisample")                                                     \
  X(PFNGLSCISSORPROC, Scissor, "glScissor")                                                 \
  X(PFNGLSHADERSOURCEPROC, ShaderSource, "glShaderSource")                                  \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D, "glTexImage2D")                                        \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri, "glTexParameteri")                               \
  X(PFNGLUNIFORM1FPROC, Uniform1f, "glUniform1f")                                           \
  X(PFNGLUNIFORM1FVPROC, Uniform1fv, "glUniform1fv")                                        \
  X(PFNGLUNIFORM1IPROC, Uniform1i, "glUniform1i")                                           \
  X(PFNGLUNIFORM3FPROC, Uniform3f, "glUniform3f")                                           \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv, "glUniform3fv")                                        \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv, "glUniformMatrix4fv")                      \
  X(PFNGLUSEPROGRAMPROC, UseProgram, "glUseProgram")                                        \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor, "glVertexAttribDivisor")             \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer, "glVertexAttribPointer")             \
  X(PFNGLVIEWPORTPROC, Viewport, "glViewport")

/// The loaded entry points; each member is called like the gl function without its prefix.
struct GlApi {
#define AVALON_GL_MEMBER(type, member, name) type member = nullptr;
  AVALON_GL_FUNCTIONS(AVALON_GL_MEMBER)
#undef AVALON_GL_MEMBER
};

/// Loads every entry point. Throws std::runtime_error naming the first missing function.
GlApi LoadGlApi(GlProcLoader loader);

}  // namespace avalon::internal
