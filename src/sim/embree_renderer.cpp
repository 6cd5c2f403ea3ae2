// Ray-cast rendering in three levels, as in Embree's tutorials:
// packet (4x4 pixels, rtcIntersect16 with the coherent flag) -> tile (16x16
// pixels) -> frame (tiles over threads).
#include "embree_renderer.hpp"

#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <emmintrin.h>

#include <algorithm>
#include <cmath>
#include <cstring>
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
  float origin[3];
  float axis_x[3], axis_y[3], axis_forward[3];  // world directions of camera x, y and -z
  float focal_px, cx, cy;
  float* depth;                // width * height
  std::uint8_t* rgb;           // 3 * width * height, or nullptr
  std::uint32_t* instance;     // width * height, or nullptr
};

constexpr int kLanes = kPacketSide * kPacketSide;

// Nearest texel with repeat wrap; row 0 is the image's top (v = 0).
inline const std::uint8_t* sample_texture(const ShadedMaterial& m, float u, float v) {
  const float fu = u - std::floor(u), fv = v - std::floor(v);  // in [0, 1)
  const int x = std::min(static_cast<int>(fu * m.texture_width), m.texture_width - 1);
  const int y = std::min(static_cast<int>(fv * m.texture_height), m.texture_height - 1);
  return m.texels + (static_cast<size_t>(y) * m.texture_width + x) * 3;
}

// The packet's 16 rays in SSE: lanes 4r..4r+3 are the four pixels of the
// packet's row r.
void set_up_rays(const FrameSetup& f, int x0, int y0, RTCRayHit16* rh, int* valid) {
  const __m128 column = _mm_add_ps(_mm_cvtepi32_ps(_mm_add_epi32(_mm_set1_epi32(x0), _mm_setr_epi32(0, 1, 2, 3))),
                                   _mm_set1_ps(0.5f));
  const __m128i column_valid = _mm_cmplt_epi32(_mm_add_epi32(_mm_set1_epi32(x0), _mm_setr_epi32(0, 1, 2, 3)),
                                               _mm_set1_epi32(f.width));
  // camera-frame direction (a, b, -1): the ray parameter is the z-depth
  const __m128 a = _mm_div_ps(_mm_sub_ps(column, _mm_set1_ps(f.cx)), _mm_set1_ps(f.focal_px));
  const __m128 ax[3] = {_mm_mul_ps(a, _mm_set1_ps(f.axis_x[0])), _mm_mul_ps(a, _mm_set1_ps(f.axis_x[1])),
                        _mm_mul_ps(a, _mm_set1_ps(f.axis_x[2]))};
  for (int row = 0; row < kPacketSide; ++row) {
    const int y = y0 + row;
    const float b = -(static_cast<float>(y) + 0.5f - f.cy) / f.focal_px;
    const int lane = kPacketSide * row;
    _mm_storeu_si128(reinterpret_cast<__m128i*>(valid + lane),
                     y < f.height ? column_valid : _mm_setzero_si128());
    float* dirs[3] = {rh->ray.dir_x, rh->ray.dir_y, rh->ray.dir_z};
    for (int k = 0; k < 3; ++k) {
      _mm_store_ps(dirs[k] + lane, _mm_add_ps(_mm_add_ps(ax[k], _mm_set1_ps(b * f.axis_y[k])),
                                              _mm_set1_ps(f.axis_forward[k])));
    }
  }
  for (int lane = 0; lane < kLanes; ++lane) {
    rh->ray.org_x[lane] = f.origin[0];
    rh->ray.org_y[lane] = f.origin[1];
    rh->ray.org_z[lane] = f.origin[2];
    rh->ray.tnear[lane] = f.min_depth_m;
    rh->ray.tfar[lane] = std::numeric_limits<float>::infinity();
    rh->ray.time[lane] = 0.0f;
    rh->ray.mask[lane] = 0xFFFFFFFFu;  // Debian's Embree has ray masks on
    rh->ray.id[lane] = static_cast<unsigned>(lane);
    rh->ray.flags[lane] = 0;
    rh->hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
    rh->hit.primID[lane] = RTC_INVALID_GEOMETRY_ID;
    rh->hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
  }
}

// Writes the packet's outputs, a row of four pixels at a time in SSE: depth,
// the Lambert headlight (the light sits at the camera) and the conversion to
// bytes; only the material and texture look-ups go lane by lane.
void shade_packet(const FrameSetup& f, const RTCRayHit16& rh, int x0, int y0) {
  alignas(16) float light[kLanes];
  alignas(16) int hit[kLanes];
  const __m128 lit = _mm_set1_ps(1.0f - f.ambient), ambient = _mm_set1_ps(f.ambient);
  const __m128 max_depth = _mm_set1_ps(f.max_depth_m), zero = _mm_setzero_ps(), one = _mm_set1_ps(1.0f);
  const __m128i invalid_id = _mm_set1_epi32(static_cast<int>(RTC_INVALID_GEOMETRY_ID));
  const bool full_rows = x0 + kPacketSide <= f.width;
  for (int row = 0; row < kPacketSide; ++row) {
    const int lane = kPacketSide * row;
    if (y0 + row >= f.height) {
      _mm_store_si128(reinterpret_cast<__m128i*>(hit + lane), _mm_setzero_si128());
      continue;
    }
    const __m128i geometry = _mm_load_si128(reinterpret_cast<const __m128i*>(rh.hit.geomID + lane));
    const __m128i hit_mask = _mm_xor_si128(_mm_cmpeq_epi32(geometry, invalid_id), _mm_set1_epi32(-1));
    _mm_store_si128(reinterpret_cast<__m128i*>(hit + lane), hit_mask);
    const __m128 t = _mm_load_ps(rh.ray.tfar + lane);
    const __m128 depth = _mm_and_ps(_mm_and_ps(_mm_castsi128_ps(hit_mask), _mm_cmple_ps(t, max_depth)), t);
    float* depth_out = f.depth + static_cast<size_t>(y0 + row) * f.width + x0;
    if (full_rows) {
      _mm_storeu_ps(depth_out, depth);
    } else {
      alignas(16) float values[kPacketSide];
      _mm_store_ps(values, depth);
      for (int i = 0; x0 + i < f.width; ++i) depth_out[i] = values[i];
    }
    if (f.rgb == nullptr) continue;
    const __m128 nx = _mm_load_ps(rh.hit.Ng_x + lane), ny = _mm_load_ps(rh.hit.Ng_y + lane),
                 nz = _mm_load_ps(rh.hit.Ng_z + lane);
    const __m128 dx = _mm_load_ps(rh.ray.dir_x + lane), dy = _mm_load_ps(rh.ray.dir_y + lane),
                 dz = _mm_load_ps(rh.ray.dir_z + lane);
    const __m128 nn = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, nx), _mm_mul_ps(ny, ny)), _mm_mul_ps(nz, nz));
    const __m128 dd = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const __m128 nn_dd = _mm_mul_ps(nn, dd);
    const __m128 dot = _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz));
    const __m128 abs_dot = _mm_andnot_ps(_mm_set1_ps(-0.0f), dot);
    const __m128 positive = _mm_cmpgt_ps(nn_dd, zero);
    const __m128 ratio = _mm_div_ps(abs_dot, _mm_sqrt_ps(_mm_or_ps(_mm_and_ps(positive, nn_dd),
                                                                   _mm_andnot_ps(positive, one))));
    const __m128 cosine = _mm_or_ps(_mm_and_ps(positive, ratio), _mm_andnot_ps(positive, one));
    _mm_store_ps(light + lane, _mm_mul_ps(_mm_set1_ps(255.0f), _mm_add_ps(ambient, _mm_mul_ps(lit, cosine))));
  }
  if (f.rgb == nullptr) return;

  // A lane's material colour (base colour times texel) and instance; the
  // four lanes of a row come back in registers, not through memory, so the
  // vector code below does not wait on store forwarding.
  struct LaneColour {
    float r, g, b;
    std::uint32_t instance;
  };
  const auto lane_colour = [&](int lane) -> LaneColour {
    if (hit[lane] == 0) return {0.0f, 0.0f, 0.0f, 0};
    const unsigned triangle = rh.hit.primID[lane];
    const TriangleTag tag = f.shading->tags[triangle];
    const ShadedMaterial& material = f.shading->materials[tag.material];
    LaneColour out{material.base_rgb[0], material.base_rgb[1], material.base_rgb[2], tag.instance};
    if (material.texels != nullptr) {
      const TriangleUv& tri = f.shading->uvs[triangle];
      const float u = rh.hit.u[lane], v = rh.hit.v[lane], w = 1.0f - u - v;
      const float tu = w * tri.uv0[0] + u * tri.uv1[0] + v * tri.uv2[0];
      const float tv = w * tri.uv0[1] + u * tri.uv1[1] + v * tri.uv2[1];
      const std::uint8_t* texel = sample_texture(material, tu, tv);
      constexpr float kInv255 = 1.0f / 255.0f;
      out.r *= texel[0] * kInv255;
      out.g *= texel[1] * kInv255;
      out.b *= texel[2] * kInv255;
    }
    return out;
  };
  const __m128 max_byte = _mm_set1_ps(255.0f), half = _mm_set1_ps(0.5f);
  for (int row = 0; row < kPacketSide && y0 + row < f.height; ++row) {
    const int lane = kPacketSide * row;
    const LaneColour c0 = lane_colour(lane), c1 = lane_colour(lane + 1), c2 = lane_colour(lane + 2),
                     c3 = lane_colour(lane + 3);
    const __m128 colour[3] = {_mm_setr_ps(c0.r, c1.r, c2.r, c3.r), _mm_setr_ps(c0.g, c1.g, c2.g, c3.g),
                              _mm_setr_ps(c0.b, c1.b, c2.b, c3.b)};
    const std::uint32_t instance[kPacketSide] = {c0.instance, c1.instance, c2.instance, c3.instance};
    const __m128i hit_mask = _mm_load_si128(reinterpret_cast<const __m128i*>(hit + lane));
    const __m128 row_light = _mm_load_ps(light + lane);
    alignas(16) std::int32_t channel[3][kPacketSide];
    for (int c = 0; c < 3; ++c) {
      const __m128 value = _mm_min_ps(max_byte, _mm_add_ps(_mm_mul_ps(colour[c], row_light), half));
      const __m128i shaded = _mm_cvttps_epi32(value);
      const __m128i background = _mm_set1_epi32(f.background[c]);
      _mm_store_si128(reinterpret_cast<__m128i*>(channel[c]),
                      _mm_or_si128(_mm_and_si128(hit_mask, shaded), _mm_andnot_si128(hit_mask, background)));
    }
    const size_t first = static_cast<size_t>(y0 + row) * f.width + x0;
    std::uint8_t* rgb = f.rgb + 3 * first;
    const int count = full_rows ? kPacketSide : f.width - x0;
    for (int i = 0; i < count; ++i) {
      rgb[3 * i + 0] = static_cast<std::uint8_t>(channel[0][i]);
      rgb[3 * i + 1] = static_cast<std::uint8_t>(channel[1][i]);
      rgb[3 * i + 2] = static_cast<std::uint8_t>(channel[2][i]);
      f.instance[first + i] = instance[i];
    }
  }
}

void render_packet(const FrameSetup& f, RTCIntersectContext* context, int x0, int y0) {
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[kLanes];
  set_up_rays(f, x0, y0, &rh, valid);
  rtcIntersect16(valid, f.scene, context, &rh);
  shade_packet(f, rh, x0, y0);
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
                     static_cast<float>(config_.ambient), {0, 0, 0}, {}, {}, {}, {},
                     static_cast<float>(camera.intrinsics.focal_px()), 0.5f * width, 0.5f * height,
                     out->depth.data(), full ? out->rgb.data() : nullptr,
                     full ? out->instance.data() : nullptr};
    const Vec3f forward = -R.col(2);
    for (int k = 0; k < 3; ++k) {
      setup.origin[k] = camera.pose.position_m[k];
      setup.axis_x[k] = R(k, 0);
      setup.axis_y[k] = R(k, 1);
      setup.axis_forward[k] = forward[k];
    }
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
