#pragma once
// How much of one object a camera sees, by ray casting: each pixel's ray is
// cast against the whole scene and against the object alone (its own BVH),
// so that
//   visible_px    = pixels whose first hit is the object,
//   unoccluded_px = pixels whose ray meets the object at all,
//   visible fraction = visible_px / unoccluded_px  (1 = nothing in front of it).
// Only the pixels inside the projection of the object's box are cast. This
// is the IoU of view points and the object coverage of image goals
// (docs/datasets.md). Thread-compatible: measure() only reads.
#include <cstdint>
#include <memory>

#include "stegnav/core/camera.hpp"
#include "stegnav/core/image.hpp"
#include "stegnav/sim/ray_caster.hpp"

namespace stegnav::dataset {

struct ObjectView {
  size_t visible_px = 0;      // pixels showing the object
  size_t unoccluded_px = 0;   // pixels that would show it were nothing in front
  size_t frame_px = 0;        // the image's pixels
  bool box_in_frame = false;  // the box's 8 corners project inside the image, in front of the camera

  double visible_fraction() const { return unoccluded_px == 0 ? 0.0 : double(visible_px) / unoccluded_px; }
  double frame_coverage() const { return frame_px == 0 ? 0.0 : double(visible_px) / frame_px; }
};

class ObjectVisibility {
 public:
  // Throws stegnav::Error naming the scene when no triangle belongs to `instance`.
  ObjectVisibility(sim::RayCasterPtr scene, std::uint32_t instance);

  std::uint32_t instance() const { return instance_; }
  const Box3f& box() const { return box_; }  // the object's triangles' bounds
  ObjectView measure(const Camera& camera) const;

 private:
  sim::RayCasterPtr scene_;
  std::shared_ptr<const sim::RayCaster> alone_;  // the object's triangles only
  std::uint32_t instance_;
  Box3f box_;
};

}  // namespace stegnav::dataset
