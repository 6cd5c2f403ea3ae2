#pragma once
// Private to src/sim: the OSMesa and OpenGL plumbing of the OSMesa renderer,
// behind RAII handles: a context, making it current for a scope, a checked
// shader program, and the offscreen framebuffer. Every failure throws
// stegnav::Error with what failed and, for shaders, the compiler's log.
//
// GL functions are linked directly from libOSMesa (GL_GLEXT_PROTOTYPES);
// GlContext checks at creation that the calls reach it.
#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace stegnav::sim {

// Throws when any GL call since the last check failed; `what` names the step.
void check_gl(const char* what);

// An offscreen OpenGL (3.3 or later) context: core profile, else compatibility.
class GlContext {
 public:
  GlContext();
  osmesa_context* get() const { return context_.get(); }

 private:
  struct Deleter {
    void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
  };
  std::unique_ptr<osmesa_context, Deleter> context_;
};

// Makes a context current on this thread for its lifetime, then releases it,
// so that the context is current nowhere between two renders.
class GlCurrentScope {
 public:
  explicit GlCurrentScope(const GlContext& context);
  ~GlCurrentScope();
  GlCurrentScope(const GlCurrentScope&) = delete;
  GlCurrentScope& operator=(const GlCurrentScope&) = delete;

 private:
  std::array<std::uint8_t, 16> window_{};  // a 2x2 dummy window: drawing goes to a GlFramebuffer
};

// Compiles and links a vertex and a fragment shader.
GLuint link_gl_program(const char* vertex_source, const char* fragment_source);

// A buffer object holding `data`, left bound to `target`.
template <typename T>
GLuint make_gl_buffer(GLenum target, const std::vector<T>& data) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
  return buffer;
}

// The offscreen render target: colour attachments rgb (RGBA8), z-depth (R32F)
// and instance (R32UI), and a 32-bit float depth buffer for the depth test.
class GlFramebuffer {
 public:
  enum Attachment { rgb = 0, depth = 1, instance = 2 };

  // (Re)allocates the attachments when the size changes, and binds them.
  void resize(int width_px, int height_px);
  // Reads an attachment into `out`, in OpenGL's bottom-up row order.
  void read(Attachment attachment, std::vector<std::uint8_t>* rgba) const;
  void read(Attachment attachment, std::vector<float>* red) const;
  void read(Attachment attachment, std::vector<std::uint32_t>* red) const;

 private:
  GLuint framebuffer_ = 0;
  std::array<GLuint, 4> renderbuffers_{};
  int width_ = -1, height_ = -1;
};

}  // namespace stegnav::sim
