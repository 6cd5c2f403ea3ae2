#include "stegnav/sim/ray_caster.hpp"

#include <limits>

#include "embree_scene.hpp"
#include "shading_table.hpp"

namespace stegnav::sim {
namespace {

void fill_ray(RTCRay* ray, const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) {
  ray->org_x = origin.x();
  ray->org_y = origin.y();
  ray->org_z = origin.z();
  ray->dir_x = direction.x();
  ray->dir_y = direction.y();
  ray->dir_z = direction.z();
  ray->tnear = t_near;
  ray->tfar = t_far;
  ray->time = 0.0f;
  ray->mask = 0xFFFFFFFFu;  // Debian's Embree has ray masks on: mask 0 would hit nothing
  ray->id = 0;
  ray->flags = 0;
}

}  // namespace

RayCaster::RayCaster(SceneAssetPtr scene, BvhQuality quality)
    : scene_(std::move(scene)),
      embree_(std::make_unique<EmbreeScene>(scene_->mesh, scene_->mesh_path,
                                            quality == BvhQuality::high ? RTC_BUILD_QUALITY_HIGH
                                                                        : RTC_BUILD_QUALITY_MEDIUM)),
      shading_(std::make_unique<ShadingTable>(*scene_)) {}

RayCaster::~RayCaster() = default;

RayHit RayCaster::cast(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit query;
  fill_ray(&query.ray, origin, direction, t_near, t_far);
  query.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  query.hit.primID = RTC_INVALID_GEOMETRY_ID;
  query.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree_->handle(), &context, &query);

  RayHit result;
  if (query.hit.geomID == RTC_INVALID_GEOMETRY_ID) return result;
  result.hit = true;
  result.distance_m = query.ray.tfar * direction.norm();
  result.triangle = query.hit.primID;
  result.u = query.hit.u;
  result.v = query.hit.v;
  const Vec3f normal(query.hit.Ng_x, query.hit.Ng_y, query.hit.Ng_z);
  const float length = normal.norm();
  result.normal = length > 0.0f ? Vec3f(normal / length) : Vec3f::UnitY();
  return result;
}

bool RayCaster::occluded(const Vec3f& origin, const Vec3f& direction, float t_near, float t_far) const {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay ray;
  fill_ray(&ray, origin, direction, t_near, t_far);
  rtcOccluded1(embree_->handle(), &context, &ray);
  return ray.tfar == -std::numeric_limits<float>::infinity();
}

}  // namespace stegnav::sim
