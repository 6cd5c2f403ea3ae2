#include "osmesa_gl.hpp"

#include <string>

#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

GLuint compile_shader(GLenum stage, const char* source, const char* what) {
  const GLuint shader = glCreateShader(stage);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 4096> log{};
    glGetShaderInfoLog(shader, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw Error(cat("osmesa renderer: the ", what, " shader does not compile: ", log.data()));
  }
  return shader;
}

}  // namespace

void check_gl(const char* what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  std::string names = gl_error_name(error);
  for (GLenum more = glGetError(); more != GL_NO_ERROR; more = glGetError()) {
    names += cat(", ", gl_error_name(more));
  }
  throw Error(cat("osmesa renderer: ", what, " failed: ", names));
}

GlContext::GlContext() {
  const int core[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                      OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  const int compat[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_.reset(OSMesaCreateContextAttribs(core, nullptr));
  if (!context_) context_.reset(OSMesaCreateContextAttribs(compat, nullptr));
  if (!context_) {
    throw Error("osmesa renderer: OSMesaCreateContextAttribs failed for OpenGL 3.3 (core and compatibility)");
  }
  GlCurrentScope current(*this);
  if (glGetString(GL_RENDERER) == nullptr) {
    // the gl* symbols resolved to another library than libOSMesa (a libGL linked first)
    throw Error("osmesa renderer: OpenGL calls do not reach the OSMesa context");
  }
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33) {
    throw Error(cat("osmesa renderer: OpenGL ", major, ".", minor, " found, 3.3 needed"));
  }
}

GlCurrentScope::GlCurrentScope(const GlContext& context) {
  if (!OSMesaMakeCurrent(context.get(), window_.data(), GL_UNSIGNED_BYTE, 2, 2)) {
    throw Error("osmesa renderer: OSMesaMakeCurrent failed");
  }
}

GlCurrentScope::~GlCurrentScope() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }

GLuint link_gl_program(const char* vertex_source, const char* fragment_source) {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile_shader(GL_VERTEX_SHADER, vertex_source, "vertex"));
  glAttachShader(program, compile_shader(GL_FRAGMENT_SHADER, fragment_source, "fragment"));
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 4096> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw Error(cat("osmesa renderer: the shader program does not link: ", log.data()));
  }
  check_gl("shader program setup");
  return program;
}

void GlFramebuffer::resize(int width_px, int height_px) {
  if (framebuffer_ == 0) {
    glGenFramebuffers(1, &framebuffer_);
    glGenRenderbuffers(static_cast<GLsizei>(renderbuffers_.size()), renderbuffers_.data());
  }
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  if (width_px == width_ && height_px == height_) return;
  const std::array<GLenum, 4> formats = {GL_RGBA8, GL_R32F, GL_R32UI, GL_DEPTH_COMPONENT32F};
  for (size_t i = 0; i < formats.size(); ++i) {
    glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
    glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width_px, height_px);
    const GLenum point = i < 3 ? GL_COLOR_ATTACHMENT0 + static_cast<GLenum>(i) : GL_DEPTH_ATTACHMENT;
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, point, GL_RENDERBUFFER, renderbuffers_[i]);
  }
  const GLenum draw[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glDrawBuffers(3, draw);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw Error(cat("osmesa renderer: the framebuffer of ", width_px, " x ", height_px,
                    " px is incomplete (status ", status, ")"));
  }
  check_gl(cat("allocating a ", width_px, " x ", height_px, " px framebuffer").c_str());
  width_ = width_px;
  height_ = height_px;
}

void GlFramebuffer::read(Attachment attachment, std::vector<std::uint8_t>* rgba) const {
  rgba->resize(static_cast<size_t>(width_) * height_ * 4);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba->data());
}

void GlFramebuffer::read(Attachment attachment, std::vector<float>* red) const {
  red->resize(static_cast<size_t>(width_) * height_);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
  glReadPixels(0, 0, width_, height_, GL_RED, GL_FLOAT, red->data());
}

void GlFramebuffer::read(Attachment attachment, std::vector<std::uint32_t>* red) const {
  red->resize(static_cast<size_t>(width_) * height_);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
  glReadPixels(0, 0, width_, height_, GL_RED_INTEGER, GL_UNSIGNED_INT, red->data());
}

}  // namespace stegnav::sim
