#pragma once
// Embree ray casting against a SceneAsset. Built once per scene (BVH build)
// and safe to query from many threads at once. Embree types stay inside
// src/sim (see embree_scene.hpp there).
#include <cstdint>
#include <memory>

#include "stegnav/core/geometry.hpp"
#include "stegnav/sim/scene_asset.hpp"

namespace stegnav::sim {

struct RayHit {
  bool hit = false;
  float distance_m = 0.0f;     // ray parameter times |direction| (metres if unit)
  std::uint32_t triangle = 0;  // index into the mesh's triangles
  float u = 0.0f, v = 0.0f;    // barycentrics of the hit in the triangle
  Vec3f normal = Vec3f::Zero();  // unit geometric normal (not oriented to the ray)
};

// BVH build quality: `high` (spatial splits) traces fastest and is what
// rendering wants; `medium` builds several times faster, for a scene that is
// traced only a little (the generator's validation of a candidate house).
enum class BvhQuality { medium, high };

class EmbreeScene;
struct ShadingTable;

class RayCaster {
 public:
  explicit RayCaster(SceneAssetPtr scene, BvhQuality quality = BvhQuality::high);
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  // First hit along origin + t * direction for t in [t_near, t_far].
  RayHit cast(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const;
  // True when anything is hit in [t_near, t_far] (occlusion query, faster).
  bool occluded(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const;

  const SceneAsset& scene() const { return *scene_; }
  const SceneAssetPtr& scene_ptr() const { return scene_; }
  // Backend internals for the renderers in src/sim (types private to src/sim).
  const EmbreeScene& embree() const { return *embree_; }
  const ShadingTable& shading() const { return *shading_; }

 private:
  SceneAssetPtr scene_;
  std::unique_ptr<EmbreeScene> embree_;
  std::unique_ptr<ShadingTable> shading_;
};

using RayCasterPtr = std::shared_ptr<const RayCaster>;

}  // namespace stegnav::sim
