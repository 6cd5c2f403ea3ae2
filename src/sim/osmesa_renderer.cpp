// The OSMesa rasterising renderer: the scene is uploaded once into an
// offscreen OpenGL context (osmesa_gl.hpp), arranged by osmesa_draw_mesh.hpp;
// every frame draws the chunks in view into a framebuffer with three colour
// attachments (rgb, linear z-depth, instance id) and reads them back
// row-flipped into a Frame.
#include "osmesa_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "osmesa_draw_mesh.hpp"
#include "osmesa_gl.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

// positions are in world metres; v_eye is the camera-frame point (x right,
// y up, looking along -z); v_triangle is the triangle's draw index, taken
// from its provoking (first) vertex.
constexpr const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_position_m;
layout(location = 1) in vec2 a_uv;
layout(location = 2) in uint a_triangle;
uniform mat4 u_eye_from_world;
uniform mat4 u_clip_from_eye;
out vec3 v_eye;
out vec2 v_uv;
flat out uint v_triangle;
void main() {
  vec4 eye = u_eye_from_world * vec4(a_position_m, 1.0);
  v_eye = eye.xyz;
  v_uv = a_uv;
  v_triangle = a_triangle;
  gl_Position = u_clip_from_eye * eye;
}
)";

// The ray caster's outputs at the fragment's pixel centre: z-depth (0 past
// max_depth_m, where rgb and instance still show the surface, as there),
// instance id, and base colour x nearest texel x Lambert headlight.
// min_depth_m is the near plane; there is no discard, so that llvmpipe can
// depth-test before shading.
constexpr const char* kFragmentShader = R"(#version 330 core
in vec3 v_eye;
in vec2 v_uv;
flat in uint v_triangle;
uniform usamplerBuffer u_triangle_instance;
uniform samplerBuffer u_triangle_normal;
uniform sampler2D u_texture;
uniform bool u_textured;
uniform vec3 u_base_color;
uniform mat3 u_eye_rotation;
uniform float u_max_depth_m;
uniform float u_ambient;
layout(location = 0) out vec4 o_rgb;
layout(location = 1) out float o_depth_m;
layout(location = 2) out uint o_instance;
void main() {
  int triangle = int(v_triangle);
  vec3 normal = u_eye_rotation * texelFetch(u_triangle_normal, triangle).xyz;
  float shade = u_ambient + (1.0 - u_ambient) * abs(dot(normal, normalize(v_eye)));
  vec3 albedo = u_base_color;
  if (u_textured) albedo *= texture(u_texture, v_uv).rgb;
  o_rgb = vec4(clamp(albedo * shade, 0.0, 1.0), 1.0);
  float depth_m = -v_eye.z;
  o_depth_m = depth_m <= u_max_depth_m ? depth_m : 0.0;
  o_instance = texelFetch(u_triangle_instance, triangle).r;
}
)";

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

// A texture buffer over `data` (one texel per triangle; at least one texel),
// bound to texture unit `unit`.
template <typename T>
void make_texture_buffer(GLenum unit, GLenum format, std::vector<T> data, size_t texel_size) {
  if (data.empty()) data.resize(texel_size, T{});
  const GLuint buffer = make_gl_buffer(GL_TEXTURE_BUFFER, data);
  GLuint texture = 0;
  glGenTextures(1, &texture);
  glActiveTexture(unit);
  glBindTexture(GL_TEXTURE_BUFFER, texture);
  glTexBuffer(GL_TEXTURE_BUFFER, format, buffer);
}

// Texture row 0 is the image's top and uv (0, 0) its top-left corner (the
// mesh loader's convention), so rows upload in order and t = v. Nearest
// texel, repeat wrap, as the ray caster samples.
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

// How a material draws: base colour and texture (0 = none).
struct DrawMaterial {
  Vec3f base_color = Vec3f::Ones();
  GLuint texture = 0;
};

// Column-major 4x4 matrices as OpenGL takes them.
using GlMatrix = std::array<float, 16>;

// World -> camera frame: the inverse of [R_world_camera | position].
GlMatrix eye_from_world(const Camera& camera) {
  const Eigen::Matrix3f R = camera.R_world_camera().transpose();
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.topLeftCorner<3, 3>() = R;
  m.topRightCorner<3, 1>() = -(R * camera.pose.position_m);
  GlMatrix out;
  Eigen::Map<Eigen::Matrix4f>(out.data()) = m;  // Eigen is column-major too
  return out;
}

// Pinhole with the principal point at the image centre, so that pixel
// centre x + 0.5 takes the ray (x + 0.5 - W/2) / f, as Camera::ray_camera.
// The far plane is at infinity: the ray caster has no far limit either.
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

// Copies bottom-up rows of `in_channels` values a pixel into `out`, top row
// first, keeping the first Channels values of each pixel.
template <typename T, int Channels>
void flip_rows(const std::vector<T>& in, int in_channels, Image<T, Channels>* out) {
  const int width = out->width(), height = out->height();
  for (int y = 0; y < height; ++y) {
    const T* row = in.data() + static_cast<size_t>(height - 1 - y) * width * in_channels;
    if (in_channels == Channels) {
      std::memcpy(out->pixel(0, y), row, sizeof(T) * width * Channels);
      continue;
    }
    for (int x = 0; x < width; ++x) std::copy_n(row + x * in_channels, Channels, out->pixel(x, y));
  }
}

class OsmesaRenderer final : public Renderer {
 public:
  OsmesaRenderer(SceneAssetPtr scene, const RenderConfig& config) : scene_(std::move(scene)), config_(config) {
    DrawMesh mesh = make_draw_mesh(*scene_);
    GlCurrentScope current(context_);
    program_ = link_gl_program(kVertexShader, kFragmentShader);
    glUseProgram(program_);
    glUniform1i(uniform("u_texture"), 0);
    glUniform1i(uniform("u_triangle_instance"), 1);
    glUniform1i(uniform("u_triangle_normal"), 2);
    glUniform1f(uniform("u_ambient"), static_cast<float>(config_.ambient));
    glUniform1f(uniform("u_max_depth_m"), static_cast<float>(config_.max_depth_m));
    upload(std::move(mesh));
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);  // the ray caster hits both sides
    glProvokingVertex(GL_FIRST_VERTEX_CONVENTION);
    check_gl(cat("uploading scene '", scene_->name, "'").c_str());
  }

  std::string name() const override { return "osmesa"; }

  void render(const Camera& camera, Frame* out) override {
    STEGNAV_CHECK(out != nullptr, "render() needs an output frame");
    camera.intrinsics.validate();
    const int width = camera.intrinsics.width_px, height = camera.intrinsics.height_px;
    GlCurrentScope current(context_);
    framebuffer_.resize(width, height);
    glViewport(0, 0, width, height);

    // the near plane is the ray caster's t_near, but at least 1 cm for depth-test precision
    const double near_m = std::max(config_.min_depth_m, 0.01);
    const GlMatrix eye = eye_from_world(camera);
    const GlMatrix clip = clip_from_eye(camera.intrinsics, near_m);
    const std::array<float, 9> rotation = {eye[0], eye[1], eye[2], eye[4], eye[5], eye[6], eye[8], eye[9], eye[10]};
    glUniformMatrix4fv(uniform("u_eye_from_world"), 1, GL_FALSE, eye.data());
    glUniformMatrix4fv(uniform("u_clip_from_eye"), 1, GL_FALSE, clip.data());
    glUniformMatrix3fv(uniform("u_eye_rotation"), 1, GL_FALSE, rotation.data());

    const Vec3f& background = config_.background_rgb;
    const GLfloat clear_rgb[] = {background.x(), background.y(), background.z(), 1.0f};
    const GLfloat clear_depth_m[] = {0.0f, 0.0f, 0.0f, 0.0f};
    const GLuint clear_instance[] = {0u, 0u, 0u, 0u};
    glClearBufferfv(GL_COLOR, GlFramebuffer::rgb, clear_rgb);
    glClearBufferfv(GL_COLOR, GlFramebuffer::depth, clear_depth_m);
    glClearBufferuiv(GL_COLOR, GlFramebuffer::instance, clear_instance);
    const GLfloat clear_window_depth = 1.0f;
    glClearBufferfv(GL_DEPTH, 0, &clear_window_depth);
    draw_chunks_in_view(camera, near_m);

    if (out->rgb.width() != width || out->rgb.height() != height) out->rgb = RgbImage(width, height);
    if (out->depth.width() != width || out->depth.height() != height) out->depth = DepthImage(width, height);
    if (out->instance.width() != width || out->instance.height() != height) {
      out->instance = InstanceImage(width, height);
    }
    framebuffer_.read(GlFramebuffer::rgb, &rgba_);
    flip_rows(rgba_, 4, &out->rgb);
    framebuffer_.read(GlFramebuffer::depth, &depth_);
    flip_rows(depth_, 1, &out->depth);
    framebuffer_.read(GlFramebuffer::instance, &instance_);
    flip_rows(instance_, 1, &out->instance);
    check_gl("rendering a frame");
  }

 private:
  GLint uniform(const char* name) const { return glGetUniformLocation(program_, name); }

  // Vertex arrays, index buffer, per-triangle texture buffers and textures.
  void upload(DrawMesh mesh) {
    GLuint vao = 0;
    glGenVertexArrays(1, &vao);
    glBindVertexArray(vao);
    make_gl_buffer(GL_ARRAY_BUFFER, mesh.positions_m);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vec3f), nullptr);
    glEnableVertexAttribArray(0);
    if (!mesh.uvs.empty()) {
      make_gl_buffer(GL_ARRAY_BUFFER, mesh.uvs);
      glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, sizeof(Vec2f), nullptr);
      glEnableVertexAttribArray(1);
    } else {
      glVertexAttrib2f(1, 0.0f, 0.0f);
    }
    make_gl_buffer(GL_ARRAY_BUFFER, mesh.vertex_triangle);
    glVertexAttribIPointer(2, 1, GL_UNSIGNED_INT, sizeof(std::uint32_t), nullptr);
    glEnableVertexAttribArray(2);
    make_gl_buffer(GL_ELEMENT_ARRAY_BUFFER, mesh.indices);
    make_texture_buffer(GL_TEXTURE1, GL_R32UI, std::move(mesh.triangle_instance), 1);
    make_texture_buffer(GL_TEXTURE2, GL_RGBA32F, std::move(mesh.triangle_normal), 4);

    glActiveTexture(GL_TEXTURE0);
    const TriangleMesh& source = scene_->mesh;
    std::vector<GLuint> textures;
    for (const Texture& texture : source.textures) {
      textures.push_back(texture.image.empty() ? 0u : upload_texture(texture.image));
    }
    for (const Material& material : source.materials) {
      DrawMaterial draw;
      draw.base_color = material.base_color;
      if (material.texture >= 0) draw.texture = textures[static_cast<size_t>(material.texture)];
      materials_.push_back(draw);
    }
    chunks_ = std::move(mesh.chunks);
  }

  // One draw call per run of consecutive chunks in view that share a material.
  void draw_chunks_in_view(const Camera& camera, double near_m) {
    const GLint base_color = uniform("u_base_color");
    const GLint textured = uniform("u_textured");
    glActiveTexture(GL_TEXTURE0);
    size_t i = 0;
    while (i < chunks_.size()) {
      if (outside_view(chunks_[i].bounds, camera, near_m)) {
        ++i;
        continue;
      }
      const DrawChunk& first = chunks_[i];
      std::uint32_t triangles = 0;
      for (; i < chunks_.size() && chunks_[i].material == first.material &&
             chunks_[i].first_triangle == first.first_triangle + triangles &&
             !outside_view(chunks_[i].bounds, camera, near_m);
           ++i) {
        triangles += chunks_[i].triangle_count;
      }
      const DrawMaterial& material = materials_[first.material];
      glUniform3f(base_color, material.base_color.x(), material.base_color.y(), material.base_color.z());
      glUniform1i(textured, material.texture != 0 ? 1 : 0);
      glBindTexture(GL_TEXTURE_2D, material.texture);
      const uintptr_t offset = uintptr_t{first.first_triangle} * 3 * sizeof(std::uint32_t);
      glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(3 * triangles), GL_UNSIGNED_INT,
                     reinterpret_cast<const void*>(offset));
    }
  }

  SceneAssetPtr scene_;
  RenderConfig config_;
  GlContext context_;  // owns every GL object below; destroying it frees them
  GLuint program_ = 0;
  std::vector<DrawMaterial> materials_;
  std::vector<DrawChunk> chunks_;
  GlFramebuffer framebuffer_;
  std::vector<std::uint8_t> rgba_;  // read-back scratch, bottom-up rows
  std::vector<float> depth_;
  std::vector<std::uint32_t> instance_;
};

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(RayCasterPtr caster, const RenderConfig& config) {
  STEGNAV_CHECK(caster != nullptr, "make_osmesa_renderer() needs a ray caster");
  validate(config);
  return std::make_unique<OsmesaRenderer>(caster->scene_ptr(), config);
}

}  // namespace stegnav::sim
