// The OSMesa rasterising renderer: the scene is uploaded once into an
// offscreen OpenGL 3.3 core context, and every frame is drawn into a
// framebuffer with three colour attachments (rgb, linear z-depth, instance id)
// read back row-flipped into a Frame.
#define GL_GLEXT_PROTOTYPES 1
#include "osmesa_renderer.hpp"

#include <GL/osmesa.h>
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

// ---- shaders ---------------------------------------------------------------

// positions are in world metres; v_eye is the camera-frame point (OpenGL
// frame: x right, y up, looking along -z).
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec2 a_uv;
uniform mat4 u_eye_from_world;
uniform mat4 u_clip_from_eye;
out vec3 v_eye;
out vec2 v_uv;
void main() {
  vec4 eye = u_eye_from_world * vec4(a_position_m, 1.0);
  v_eye = eye.xyz;
  v_uv = a_uv;
  gl_Position = u_clip_from_eye * eye;
}
)";

// Triangles are drawn in batches of one material; gl_PrimitiveID counts from
// 0 in every draw call, so u_first_triangle turns it into an index into the
// per-triangle buffers (instance id, world geometric normal).
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_eye;
in vec2 v_uv;
uniform usamplerBuffer u_triangle_instance;
uniform samplerBuffer u_triangle_normal;
uniform sampler2D u_texture;
uniform bool u_textured;
uniform vec3 u_base_color;
uniform int u_first_triangle;
uniform mat3 u_eye_rotation;
uniform float u_min_depth_m;
uniform float u_max_depth_m;
uniform float u_ambient;
layout(location = 0) out vec4 o_rgb;
layout(location = 1) out float o_depth_m;
layout(location = 2) out uint o_instance;
void main() {
  // the ray caster's t_near: a surface closer than min_depth_m lets the ray through
  float depth_m = -v_eye.z;
  if (depth_m < u_min_depth_m) discard;
  int triangle = u_first_triangle + gl_PrimitiveID;
  vec3 normal = u_eye_rotation * texelFetch(u_triangle_normal, triangle).xyz;
  float shade = u_ambient + (1.0 - u_ambient) * abs(dot(normal, normalize(v_eye)));
  vec3 albedo = u_base_color;
  if (u_textured) albedo *= texture(u_texture, v_uv).rgb;
  o_rgb = vec4(clamp(albedo * shade, 0.0, 1.0), 1.0);
  // as the ray caster: past max_depth_m the surface still colours rgb and
  // instance, only its depth reads 0
  o_depth_m = depth_m <= u_max_depth_m ? depth_m : 0.0;
  o_instance = texelFetch(u_triangle_instance, triangle).r;
}
)";

// ---- GL error handling -----------------------------------------------------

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

// Throws when any GL call since the last check failed; `what` names the step.
void check_gl(const char* what) {
  const GLenum error = glGetError();
  if (error == GL_NO_ERROR) return;
  std::string names = gl_error_name(error);
  for (GLenum more = glGetError(); more != GL_NO_ERROR; more = glGetError()) {
    names += cat(", ", gl_error_name(more));
  }
  throw Error(cat("osmesa renderer: ", what, " failed: ", names));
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
    throw Error(cat("osmesa renderer: ", what, " shader does not compile: ", log.data()));
  }
  return shader;
}

GLuint link_program() {
  const GLuint program = glCreateProgram();
  glAttachShader(program, compile_shader(GL_VERTEX_SHADER, kVertexShader, "vertex"));
  glAttachShader(program, compile_shader(GL_FRAGMENT_SHADER, kFragmentShader, "fragment"));
  glLinkProgram(program);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::array<char, 4096> log{};
    glGetProgramInfoLog(program, static_cast<GLsizei>(log.size()), nullptr, log.data());
    throw Error(cat("osmesa renderer: shader program does not link: ", log.data()));
  }
  check_gl("shader program setup");
  return program;
}

// ---- context ---------------------------------------------------------------

struct ContextDeleter {
  void operator()(osmesa_context* context) const { OSMesaDestroyContext(context); }
};
using ContextHandle = std::unique_ptr<osmesa_context, ContextDeleter>;

// An OpenGL 3.3 core context, or a compatibility one of at least 3.3.
ContextHandle create_context() {
  const int core[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                      OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                      OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  const int compat[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                        OSMESA_PROFILE, OSMESA_COMPAT_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  ContextHandle context(OSMesaCreateContextAttribs(core, nullptr));
  if (!context) context.reset(OSMesaCreateContextAttribs(compat, nullptr));
  if (!context) throw Error("osmesa renderer: OSMesaCreateContextAttribs failed for OpenGL 3.3 core and compat");
  return context;
}

// Makes a context current on this thread for its lifetime, then releases it,
// so the context is never current anywhere while no render() runs.
class CurrentContext {
 public:
  CurrentContext(osmesa_context* context, std::array<std::uint8_t, 16>* buffer) {
    // the window-system buffer is a 2x2 dummy: all drawing goes to our framebuffer
    if (!OSMesaMakeCurrent(context, buffer->data(), GL_UNSIGNED_BYTE, 2, 2)) {
      throw Error("osmesa renderer: OSMesaMakeCurrent failed");
    }
  }
  ~CurrentContext() { OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0); }
  CurrentContext(const CurrentContext&) = delete;
  CurrentContext& operator=(const CurrentContext&) = delete;
};

// ---- scene upload ----------------------------------------------------------

// One draw call: the triangles of one material, contiguous in the index buffer.
struct Batch {
  Vec3f base_color = Vec3f::Ones();
  GLuint texture = 0;      // 0 = untextured
  GLint first_triangle = 0;  // in draw order
  GLsizei triangle_count = 0;
};

template <typename T>
GLuint make_buffer(GLenum target, const std::vector<T>& data) {
  GLuint buffer = 0;
  glGenBuffers(1, &buffer);
  glBindBuffer(target, buffer);
  glBufferData(target, static_cast<GLsizeiptr>(data.size() * sizeof(T)), data.data(), GL_STATIC_DRAW);
  return buffer;
}

// A texture buffer view of `data` (one texel per triangle), bound to `unit`.
template <typename T>
void make_texture_buffer(GLenum unit, GLenum format, const std::vector<T>& data) {
  const GLuint buffer = make_buffer(GL_TEXTURE_BUFFER, data);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glActiveTexture(unit);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
}

// Texture row 0 is the image top and uv (0, 0) its top-left corner (the mesh
// loader's convention), so rows upload in order and t = v; nearest, repeat.
GLuint upload_texture(const RgbImage& image) {
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glBindTexture(GL_TEXTURE_2D, texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB8, image.width(), image.height(), 0, GL_RGB, GL_UNSIGNED_BYTE,
               image.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, 0);
  return texture;
}

// Unit geometric normal of every triangle (zero for degenerate ones), padded to vec4.
std::vector<float> triangle_normals(const TriangleMesh& mesh, const std::vector<std::uint32_t>& order) {
  std::vector<float> normals(order.size() * 4, 0.0f);
  for (size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t* v = &mesh.indices[3 * static_cast<size_t>(order[i])];
    const Eigen::Vector3d p0 = mesh.positions_m[v[0]].cast<double>();
    const Eigen::Vector3d n = (mesh.positions_m[v[1]].cast<double>() - p0)
                                  .cross(mesh.positions_m[v[2]].cast<double>() - p0);
    const double length = n.norm();
    if (length == 0.0) continue;
    for (int k = 0; k < 3; ++k) normals[4 * i + k] = static_cast<float>(n[k] / length);
  }
  return normals;
}

// Uploads vertices, triangles (sorted by material) and textures into the
// current context's VAO; returns the draw batches.
std::vector<Batch> upload_scene(const SceneAsset& scene) {
  const TriangleMesh& mesh = scene.mesh;
  mesh.validate(cat("osmesa renderer: scene '", scene.name, "'"));
  GLuint vao = 0;
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);

  make_buffer(GL_ARRAY_BUFFER, mesh.positions_m);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), nullptr);
  glEnableVertexAttribArray(0);
  if (!mesh.uvs.empty()) {
    make_buffer(GL_ARRAY_BUFFER, mesh.uvs);
    glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vec2f), nullptr);
    glEnableVertexAttribArray(1);
  } else {
    glVertexAttrib2f(1, 0.0f, 0.0f);
  }

  // draw order: triangles grouped by material, stable within a material
  std::vector<std::uint32_t> order(mesh.triangle_count());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) {
    return mesh.triangle_material[a] < mesh.triangle_material[b];
  });
  std::vector<std::uint32_t> indices(3 * order.size());
  std::vector<std::uint32_t> instances(order.size());
  for (size_t i = 0; i < order.size(); ++i) {
    std::copy_n(&mesh.indices[3 * static_cast<size_t>(order[i])], 3, &indices[3 * i]);
    instances[i] = scene.instance_of_triangle(order[i]);
  }
  make_buffer(GL_ELEMENT_ARRAY_BUFFER, indices);
  make_texture_buffer(GL_TEXTURE1, GL_R32UI, instances);
  make_texture_buffer(GL_TEXTURE2, GL_RGBA32F, triangle_normals(mesh, order));

  glActiveTexture(GL_TEXTURE0);
  std::vector<GLuint> textures;
  for (const Texture& texture : mesh.textures) {
    textures.push_back(texture.image.empty() ? 0u : upload_texture(texture.image));
  }
  std::vector<Batch> batches;
  for (size_t i = 0; i < order.size(); ++i) {
    const std::uint32_t material = mesh.triangle_material[order[i]];
    if (i == 0 || material != mesh.triangle_material[order[i - 1]]) {
      Batch batch;
      batch.base_color = mesh.materials[material].base_color;
      const int texture = mesh.materials[material].texture;
      batch.texture = texture >= 0 ? textures[static_cast<size_t>(texture)] : 0u;
      batch.first_triangle = static_cast<GLint>(i);
      batches.push_back(batch);
    }
    ++batches.back().triangle_count;
  }
  check_gl(cat("uploading scene '", scene.name, "'").c_str());
  return batches;
}

// ---- framebuffer -----------------------------------------------------------

enum Attachment { kRgb = 0, kDepth = 1, kInstance = 2 };

// The offscreen target: rgb (RGBA8), z-depth (R32F), instance (R32UI) and a
// 32-bit float depth buffer for the depth test.
class Framebuffer {
 public:
  void resize(int width_px, int height_px) {
    if (width_px == width_ && height_px == height_) return;
    if (framebuffer_ == 0) {
      glGenFramebuffers(1, &framebuffer_);
      glGenRenderbuffers(static_cast<GLsizei>(renderbuffers_.size()), renderbuffers_.data());
    }
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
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
      throw Error(cat("osmesa renderer: framebuffer of ", width_px, "x", height_px,
                      " px is incomplete (status 0x", std::hex, status, ")"));
    }
    check_gl("framebuffer setup");
    width_ = width_px;
    height_ = height_px;
  }

 private:
  GLuint framebuffer_ = 0;
  std::array<GLuint, 4> renderbuffers_{};
  int width_ = -1, height_ = -1;
};

// Reads one attachment into `scratch` in OpenGL's bottom-up row order.
template <typename T>
void read_attachment(Attachment attachment, GLenum format, GLenum type, int channels, int width, int height,
                     std::vector<T>* scratch) {
  scratch->resize(static_cast<size_t>(width) * height * channels);
  glReadBuffer(GL_COLOR_ATTACHMENT0 + attachment);
  glReadPixels(0, 0, width, height, format, type, scratch->data());
}

// Copies bottom-up rows of `in_channels` values a pixel into `out`, top row
// first, keeping the first Channels values of each pixel.
template <typename T, int Channels>
void flip_rows(const std::vector<T>& in, int in_channels, Image<T, Channels>* out) {
  const int width = out->width();
  const int height = out->height();
  for (int y = 0; y < height; ++y) {
    const T* row = in.data() + static_cast<size_t>(height - 1 - y) * width * in_channels;
    if (in_channels == Channels) {
      std::memcpy(out->pixel(0, y), row, sizeof(T) * width * Channels);
      continue;
    }
    for (int x = 0; x < width; ++x) std::copy_n(row + x * in_channels, Channels, out->pixel(x, y));
  }
}

// ---- the renderer ----------------------------------------------------------

void validate(const RenderConfig& config) {
  if (!(config.min_depth_m >= 0.0)) {
    throw Error(cat("render.min_depth_m = ", config.min_depth_m, ": must be >= 0"));
  }
  if (!(config.max_depth_m > config.min_depth_m) || !std::isfinite(config.max_depth_m)) {
    throw Error(cat("render.max_depth_m = ", config.max_depth_m, ": must be finite and > min_depth_m = ",
                    config.min_depth_m));
  }
  if (!(config.ambient >= 0.0 && config.ambient <= 1.0)) {
    throw Error(cat("render.ambient = ", config.ambient, ": must be in [0, 1]"));
  }
}

// Column-major 4x4 matrices as OpenGL takes them.
using GlMatrix = std::array<float, 16>;

// World -> camera frame: the inverse of [R_world_camera | position].
GlMatrix eye_from_world(const Camera& camera) {
  const Eigen::Matrix3f R = camera.R_world_camera().transpose();
  const Vec3f t = -(R * camera.pose.position_m);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = R;
  m.topRightCorner<3, 1>() = t;
  GlMatrix out;
  Eigen::Map<Eigen::Matrix4f>(out.data()) = m;  // Eigen is column-major too
  return out;
}

// Pinhole with the principal point at the image centre: pixel centre x + 0.5
// maps to the ray (x + 0.5 - W/2) / f, as Camera::ray_camera. The far plane
// is at infinity (the ray caster has no far limit either).
GlMatrix clip_from_eye(const CameraIntrinsics& intrinsics, double near_m) {
  const double f = intrinsics.focal_px();
  GlMatrix m{};
  m[0] = static_cast<float>(2.0 * f / intrinsics.width_px);
  m[5] = static_cast<float>(2.0 * f / intrinsics.height_px);
  m[10] = -1.0f;
  m[11] = -1.0f;
  m[14] = static_cast<float>(-2.0 * near_m);
  return m;
}

class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer(SceneAssetPtr scene, const RenderConfig& config)
      : scene_(std::move(scene)), config_(config), context_(create_context()) {
    CurrentContext current(context_.get(), &window_buffer_);
    if (glGetString(GL_RENDERER) == nullptr) {
      // happens when the gl* symbols resolve to another libGL than libOSMesa
      throw Error("osmesa renderer: OpenGL calls do not reach the OSMesa context");
    }
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 33) {
      throw Error(cat("osmesa renderer: OpenGL ", major, ".", minor, " found, 3.3 needed"));
    }
    program_ = link_program();
    glUseProgram(program_);
    glUniform1i(uniform("u_texture"), 0);
    glUniform1i(uniform("u_triangle_instance"), 1);
    glUniform1i(uniform("u_triangle_normal"), 2);
    glUniform1f(uniform("u_ambient"), static_cast<float>(config_.ambient));
    glUniform1f(uniform("u_min_depth_m"), static_cast<float>(config_.min_depth_m));
    glUniform1f(uniform("u_max_depth_m"), static_cast<float>(config_.max_depth_m));
    batches_ = upload_scene(*scene_);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // the ray caster hits both sides
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    check_gl("context setup");
  }

  void render(const Camera& camera, Frame* out) override {
    STEGNAV_CHECK(out != nullptr, "render() needs an output frame");
    camera.intrinsics.validate();
    const int width = camera.intrinsics.width_px;
    const int height = camera.intrinsics.height_px;
    CurrentContext current(context_.get(), &window_buffer_);
    framebuffer_.resize(width, height);
    glViewport(0, 0, width, height);

    // near plane at the ray caster's t_near, but at least 1 cm for depth-test precision
    const double near_m = std::max(config_.min_depth_m, 0.01);
    const GlMatrix eye = eye_from_world(camera);
    const GlMatrix clip = clip_from_eye(camera.intrinsics, near_m);
    const std::array<float, 9> rotation = {eye[0], eye[1], eye[2], eye[4], eye[5], eye[6], eye[8], eye[9], eye[10]};
    glUniformMatrix4fv(uniform("u_eye_from_world"), 1, GL_FALSE, eye.data());
    glUniformMatrix4fv(uniform("u_clip_from_eye"), 1, GL_FALSE, clip.data());
    glUniformMatrix3fv(uniform("u_eye_rotation"), 1, GL_FALSE, rotation.data());

    const Vec3f& bg = config_.background_rgb;
    const GLfloat clear_rgb[] = {bg.x(), bg.y(), bg.z(), 1.0f};
    const GLfloat clear_depth_m[] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLuint clear_instance[] = {0u, 0u, 0u, 0u};
    glClearBufferfv(GL_COLOR, kRgb, clear_rgb);
    glClearBufferfv(GL_COLOR, kDepth, clear_depth_m);
    glClearBufferuiv(GL_COLOR, kInstance, clear_instance);
    glClearBufferfi(GL_DEPTH_STENCIL, 0, 1.0f, 0);
    draw_batches();

    out->rgb = RgbImage(width, height);
    out->depth = DepthImage(width, height);
    out->instance = InstanceImage(width, height);
    read_back(width, height, out);
    check_gl("rendering a frame");
  }

  std::string name() const override { return "osmesa"; }

 private:
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

  void draw_batches() {
    const GLint first_triangle = uniform("u_first_triangle");
    const GLint base_color = uniform("u_base_color");
    const GLint textured = uniform("u_textured");
    glActiveTexture(GL_TEXTURE0);
    for (const Batch& batch : batches_) {
      glUniform1i(first_triangle, batch.first_triangle);
      glUniform3f(base_color, batch.base_color.x(), batch.base_color.y(), batch.base_color.z());
      glUniform1i(textured, batch.texture != 0 ? 1 : 0);
      glBindTexture(GL_TEXTURE_2D, batch.texture);
      const auto offset = static_cast<uintptr_t>(batch.first_triangle) * 3 * sizeof(std::uint32_t);
      glDrawElements(GL_TRIANGLES, 3 * batch.triangle_count, GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(offset));
    }
  }

  void read_back(int width, int height, Frame* out) {
    read_attachment(kRgb, GL_RGBA, GL_UNSIGNED_BYTE, 4, width, height, &byte_scratch_);
    flip_rows(byte_scratch_, 4, &out->rgb);
    read_attachment(kDepth, GL_RED, GL_FLOAT, 1, width, height, &float_scratch_);
    flip_rows(float_scratch_, 1, &out->depth);
    read_attachment(kInstance, GL_RED_INTEGER, GL_UNSIGNED_INT, 1, width, height, &uint_scratch_);
    flip_rows(uint_scratch_, 1, &out->instance);
  }

  SceneAssetPtr scene_;
  RenderConfig config_;
  std::array<std::uint8_t, 16> window_buffer_{};
  ContextHandle context_;  // owns every GL object below; destroying it frees them
  GLuint program_ = 0;
  std::vector<Batch> batches_;
  Framebuffer framebuffer_;
  std::vector<std::uint8_t> byte_scratch_;
  std::vector<float> float_scratch_;
  std::vector<std::uint32_t> uint_scratch_;
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(RayCasterPtr caster, const RenderConfig& config) {
  STEGNAV_CHECK(caster != nullptr, "make_osmesa_renderer() needs a ray caster");
  validate(config);
  return std::make_unique<OsmesaRenderer>(caster->scene_ptr(), config);
}

}  // namespace stegnav::sim
