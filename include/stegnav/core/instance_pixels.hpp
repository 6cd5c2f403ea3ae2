#pragma once
// The pixels of an instance image grouped by instance id, in two passes over
// the image and one allocation (a counting sort): each visible instance's
// pixel count, tight box and valid depths. What the simulated detector and
// the evaluation's "seen" record read from a frame, at every view.
#include <cstdint>
#include <vector>

#include "stegnav/core/detection.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav {

struct InstancePixels {
  std::uint32_t id = 0;
  int area_px = 0;  // pixels with this id
  Box2i box;        // tight box of those pixels
  // [depth_begin, depth_end) in InstancePixelGroups::depths_m: the pixels'
  // depths that are valid (> 0), in image order
  size_t depth_begin = 0, depth_end = 0;
};

class InstancePixelGroups {
 public:
  // Groups `instance` (id 0 is background and left out); `depth` must have
  // the same size. Reuses its buffers between calls.
  void group(const InstanceImage& instance, const DepthImage& depth);

  const std::vector<InstancePixels>& instances() const { return instances_; }  // by increasing id
  // Median of the instance's valid depths (the upper one of an even count),
  // or +inf when it has none; reorders its depths.
  double median_depth_m(const InstancePixels& pixels);

 private:
  std::vector<InstancePixels> instances_;
  std::vector<float> depths_m_;
  std::vector<std::uint32_t> slot_;  // per id: 1 + its index in instances_, 0 = not seen
};

}  // namespace stegnav
