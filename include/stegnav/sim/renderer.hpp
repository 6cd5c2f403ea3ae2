#pragma once
// RGB-D + instance rendering of a scene from a pinhole camera.
#include <memory>
#include <string>

#include "stegnav/core/camera.hpp"
#include "stegnav/core/image.hpp"
#include "stegnav/sim/ray_caster.hpp"

namespace stegnav::sim {

// What one camera sees. depth is z-depth along the optical axis (in metres),
// 0 where nothing is hit or the hit lies beyond max_depth_m (a depth sensor's
// range); rgb and instance still show surfaces beyond it, as a camera would.
// instance is the semantic id, 0 = none.
struct Frame {
  RgbImage rgb;
  DepthImage depth;
  InstanceImage instance;
};

struct RenderConfig {
  double max_depth_m = 10.0;  // depth beyond this reads 0 (no hit)
  double min_depth_m = 0.0;   // near clipping distance (in metres)
  double ambient = 0.25;      // share of unshaded light in the headlight model, [0, 1]
  int threads = 0;            // render threads for one frame; 0 = all cores
  Vec3f background_rgb = Vec3f::Zero();  // colour where nothing is hit, [0, 1]
};

enum class RendererKind { embree, embree_raw_depth, osmesa };
RendererKind parse_renderer_kind(const std::string& name);
std::string to_string(RendererKind kind);

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Fills *out (resized to the camera's image size).
  virtual void render(const Camera& camera, Frame* out) = 0;
  virtual std::string name() const = 0;
};

// `caster` is shared read-only; the OSMesa renderer uses only its scene.
std::unique_ptr<Renderer> make_renderer(RendererKind kind, RayCasterPtr caster,
                                        const RenderConfig& config = {});

}  // namespace stegnav::sim
