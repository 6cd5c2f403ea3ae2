#pragma once
// What an open-vocabulary detector reports for one RGB-D view, and the
// interface every detector (simulated or learned) implements.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "stegnav/core/image.hpp"

namespace stegnav::perception {

// A ground-truth semantic instance id as it appears in an InstanceImage.
// Only the eval side handles these; a Detection never carries one.
enum class InstanceId : std::uint32_t {};

// An axis-aligned pixel box, half-open: columns [x0, x1), rows [y0, y1).
struct Box2i {
  int x0 = 0;  // first column (in pixels)
  int y0 = 0;  // first row (in pixels)
  int x1 = 0;  // one past the last column (in pixels)
  int y1 = 0;  // one past the last row (in pixels)

  int width_px() const { return x1 - x0; }
  int height_px() const { return y1 - y0; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const Box2i& o) const {
    return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1;
  }
};

// A binary mask cropped to its detection's box: width_px() x height_px() of
// the box, pixel (x, y) of the mask is frame pixel (box.x0 + x, box.y0 + y);
// 255 = object, 0 = not.
using Mask = Image<std::uint8_t, 1>;

struct Detection {
  std::string category;     // a vocabulary category, e.g. "chair"
  float confidence = 0.0f;  // detector score in [0, 1]
  Box2i box;                // tight box of the (uneroded) visible object
  Mask mask;                // cropped to `box` (see Mask)
};

// Which draw of the noise a simulated detection is: the same key gives the
// same detections. Learned detectors ignore it.
struct NoiseKey {
  std::uint64_t seed = 0;     // run seed
  std::uint64_t episode = 0;  // episode index
  std::uint32_t step = 0;     // high-level step in the episode
  std::uint32_t view = 0;     // view (heading) index within the step
};

// One view handed to a detector. The pointers are borrowed for the call.
// instance and instance_category are ground truth: only the eval side fills
// them, and only the simulated detector reads them.
struct DetectorInput {
  const RgbImage* rgb = nullptr;      // the view's colour image
  const DepthImage* depth = nullptr;  // z-depth (in metres), 0 = no hit
  const InstanceImage* instance = nullptr;  // simulated detector only
  const std::unordered_map<InstanceId, std::string>* instance_category = nullptr;  // simulated only
  NoiseKey noise;                     // simulated detector only
};

class Detector {
 public:
  virtual ~Detector() = default;
  // Detections in the view, in a deterministic order.
  virtual std::vector<Detection> detect(const DetectorInput& input) = 0;
};

}  // namespace stegnav::perception
