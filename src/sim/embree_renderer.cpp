// Ray-cast rendering in three levels, as in Embree's tutorials:
// packet (4x4 pixels, rtcIntersect16 with the coherent flag) -> tile (16x16
// pixels) -> frame (tiles over threads).
#include "embree_renderer.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "embree_scene.hpp"
#include "shading_table.hpp"

namespace stegnav::sim {
namespace {

constexpr int kPacketSide = 4;  // 4 x 4 = 16 rays a packet
constexpr int kTileSide = 16;

// Everything a tile needs, fixed for one frame.
struct FrameSetup {
  RTCScene scene;
  const ShadingTable* shading;
  int width, height;
  float min_depth_m, max_depth_m, ambient;
  std::uint8_t background[3];
  Vec3f origin;
  Vec3f axis_x, axis_y, axis_forward;  // world directions of camera x, y and -z
  float focal_px, cx, cy;
  float* depth;                // width * height
  std::uint8_t* rgb;           // 3 * width * height, or nullptr
  std::uint32_t* instance;     // width * height, or nullptr
};

// Nearest texel with repeat wrap; row 0 is the image's top (v = 0).
inline const std::uint8_t* sample_texture(const ShadedMaterial& m, float u, float v) {
  const float fu = u - std::floor(u), fv = v - std::floor(v);  // in [0, 1)
  const int x = std::min(static_cast<int>(fu * m.texture_width), m.texture_width - 1);
  const int y = std::min(static_cast<int>(fv * m.texture_height), m.texture_height - 1);
  return m.texels + (static_cast<size_t>(y) * m.texture_width + x) * 3;
}

// Writes the outputs of one pixel from its packet lane.
inline void shade_lane(const FrameSetup& f, const RTCRayHit16& rh, int lane, size_t pixel) {
  const bool hit = rh.hit.geomID[lane] != RTC_INVALID_GEOMETRY_ID;
  const float depth = rh.ray.tfar[lane];
  f.depth[pixel] = (hit && depth <= f.max_depth_m) ? depth : 0.0f;
  if (f.rgb == nullptr) return;

  std::uint8_t* rgb = f.rgb + 3 * pixel;
  if (!hit) {
    rgb[0] = f.background[0];
    rgb[1] = f.background[1];
    rgb[2] = f.background[2];
    f.instance[pixel] = 0;
    return;
  }
  const unsigned triangle = rh.hit.primID[lane];
  const TriangleTag tag = f.shading->tags[triangle];
  f.instance[pixel] = tag.instance;

  const ShadedMaterial& material = f.shading->materials[tag.material];
  float r = material.base_rgb[0], g = material.base_rgb[1], b = material.base_rgb[2];
  if (material.texels != nullptr) {
    const TriangleUv& tri = f.shading->uvs[triangle];
    const float u = rh.hit.u[lane], v = rh.hit.v[lane], w = 1.0f - u - v;
    const float tu = w * tri.uv0[0] + u * tri.uv1[0] + v * tri.uv2[0];
    const float tv = w * tri.uv0[1] + u * tri.uv1[1] + v * tri.uv2[1];
    const std::uint8_t* texel = sample_texture(material, tu, tv);
    constexpr float kInv255 = 1.0f / 255.0f;
    r *= texel[0] * kInv255;
    g *= texel[1] * kInv255;
    b *= texel[2] * kInv255;
  }
  // Lambert headlight: the light sits at the camera
  const float nx = rh.hit.Ng_x[lane], ny = rh.hit.Ng_y[lane], nz = rh.hit.Ng_z[lane];
  const float dx = rh.ray.dir_x[lane], dy = rh.ray.dir_y[lane], dz = rh.ray.dir_z[lane];
  const float nn_dd = (nx * nx + ny * ny + nz * nz) * (dx * dx + dy * dy + dz * dz);
  const float cosine = nn_dd > 0.0f ? std::fabs(nx * dx + ny * dy + nz * dz) / std::sqrt(nn_dd) : 1.0f;
  const float scale = 255.0f * (f.ambient + (1.0f - f.ambient) * cosine);
  rgb[0] = static_cast<std::uint8_t>(std::min(255.0f, r * scale + 0.5f));
  rgb[1] = static_cast<std::uint8_t>(std::min(255.0f, g * scale + 0.5f));
  rgb[2] = static_cast<std::uint8_t>(std::min(255.0f, b * scale + 0.5f));
}

void render_packet(const FrameSetup& f, RTCIntersectContext* context, int x0, int y0) {
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[16];
  const float t_near = f.min_depth_m;
  for (int lane = 0; lane < 16; ++lane) {
    const int x = x0 + lane % kPacketSide;
    const int y = y0 + lane / kPacketSide;
    valid[lane] = (x < f.width && y < f.height) ? -1 : 0;
    // camera-frame direction (a, b, -1): the ray parameter is the z-depth
    const float a = (x + 0.5f - f.cx) / f.focal_px;
    const float b = -(y + 0.5f - f.cy) / f.focal_px;
    const Vec3f dir = a * f.axis_x + b * f.axis_y + f.axis_forward;
    rh.ray.org_x[lane] = f.origin.x();
    rh.ray.org_y[lane] = f.origin.y();
    rh.ray.org_z[lane] = f.origin.z();
    rh.ray.dir_x[lane] = dir.x();
    rh.ray.dir_y[lane] = dir.y();
    rh.ray.dir_z[lane] = dir.z();
    rh.ray.tnear[lane] = t_near;
    rh.ray.tfar[lane] = std::numeric_limits<float>::infinity();
    rh.ray.time[lane] = 0.0f;
    rh.ray.mask[lane] = 0xFFFFFFFFu;  // Debian's Embree has ray masks on
    rh.ray.id[lane] = static_cast<unsigned>(lane);
    rh.ray.flags[lane] = 0;
    rh.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, f.scene, context, &rh);
  for (int lane = 0; lane < 16; ++lane) {
    if (valid[lane] == 0) continue;
    const size_t pixel = static_cast<size_t>(y0 + lane / kPacketSide) * f.width + x0 + lane % kPacketSide;
    shade_lane(f, rh, lane, pixel);
  }
}

void render_tile(const FrameSetup& f, int tile_x, int tile_y) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  const int x_end = std::min(f.width, (tile_x + 1) * kTileSide);
  const int y_end = std::min(f.height, (tile_y + 1) * kTileSide);
  for (int y = tile_y * kTileSide; y < y_end; y += kPacketSide) {
    for (int x = tile_x * kTileSide; x < x_end; x += kPacketSide) render_packet(f, &context, x, y);
  }
}

class EmbreeRenderer final : public Renderer {
 public:
  EmbreeRenderer(RayCasterPtr caster, const RenderConfig& config, EmbreeOutputs outputs)
      : caster_(std::move(caster)), config_(config), outputs_(outputs),
        arena_(config.threads > 0 ? config.threads : tbb::task_arena::automatic) {}

  std::string name() const override {
    return outputs_ == EmbreeOutputs::full ? "embree" : "embree-raw-depth";
  }

  void render(const Camera& camera, Frame* out) override {
    camera.intrinsics.validate();
    const int width = camera.intrinsics.width_px, height = camera.intrinsics.height_px;
    resize(out, width, height);
    const Eigen::Matrix3f R = camera.R_world_camera();
    const bool full = outputs_ == EmbreeOutputs::full;
    FrameSetup setup{caster_->embree().handle(), &caster_->shading(), width, height,
                     static_cast<float>(config_.min_depth_m), static_cast<float>(config_.max_depth_m),
                     static_cast<float>(config_.ambient), {0, 0, 0}, camera.pose.position_m,
                     R.col(0), R.col(1), -R.col(2), static_cast<float>(camera.intrinsics.focal_px()),
                     0.5f * width, 0.5f * height, out->depth.data(),
                     full ? out->rgb.data() : nullptr, full ? out->instance.data() : nullptr};
    for (int c = 0; c < 3; ++c) {
      setup.background[c] = static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(config_.background_rgb[c], 0.0f, 1.0f)));
    }
    const int tiles_x = (width + kTileSide - 1) / kTileSide;
    const int tiles_y = (height + kTileSide - 1) / kTileSide;
    const int tiles = tiles_x * tiles_y;
    auto run = [&](int first, int last) {
      set_ftz_daz();
      for (int tile = first; tile < last; ++tile) render_tile(setup, tile % tiles_x, tile / tiles_x);
    };
    if (config_.threads == 1) {
      run(0, tiles);
      return;
    }
    arena_.execute([&] {
      tbb::parallel_for(tbb::blocked_range<int>(0, tiles, 4),
                        [&](const tbb::blocked_range<int>& r) { run(r.begin(), r.end()); });
    });
  }

 private:
  void resize(Frame* out, int width, int height) const {
    if (out->depth.width() != width || out->depth.height() != height) out->depth = DepthImage(width, height);
    if (outputs_ == EmbreeOutputs::depth_only) {
      out->rgb = RgbImage();
      out->instance = InstanceImage();
      return;
    }
    if (out->rgb.width() != width || out->rgb.height() != height) out->rgb = RgbImage(width, height);
    if (out->instance.width() != width || out->instance.height() != height) {
      out->instance = InstanceImage(width, height);
    }
  }

  RayCasterPtr caster_;
  RenderConfig config_;
  EmbreeOutputs outputs_;
  tbb::task_arena arena_;
};

}  // namespace

std::unique_ptr<Renderer> make_embree_renderer(RayCasterPtr caster, const RenderConfig& config,
                                               EmbreeOutputs outputs) {
  return std::make_unique<EmbreeRenderer>(std::move(caster), config, outputs);
}

}  // namespace stegnav::sim
