#pragma once
// What an open-vocabulary detector reports for one RGB-D view, and the
// interface every detector (simulated or learned) implements.
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "stegnav/core/camera.hpp"
#include "stegnav/core/detection.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav::perception {

// A ground-truth semantic instance id as it appears in an InstanceImage.
// Only the eval side handles these; a Detection never carries one.
enum class InstanceId : std::uint32_t {};

// The value types (Box2i, Mask, Detection) live in core, because an agent's
// Observation carries detections; they are the same types here.
using stegnav::Box2i;
using stegnav::Detection;
using stegnav::Mask;

// Which draw of the noise a simulated detection is: the same key gives the
// same detections. Learned detectors ignore it.
struct NoiseKey {
  std::uint64_t seed = 0;     // run seed
  std::uint64_t episode = 0;  // episode index
  std::uint32_t step = 0;     // high-level step in the episode
  std::uint32_t view = 0;     // view (heading) index within the step
  // the scene (a hash of its id): what persists in a scene across views and
  // episodes (an instance's detectability, its look-alike label, a false
  // positive on a wall) is drawn from (seed, scene, instance)
  std::uint64_t scene = 0;
};

// NoiseKey::scene for a scene id (FNV-1a of the id, e.g. the mesh file's stem).
inline std::uint64_t scene_noise_key(const std::string& scene_id) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : scene_id) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

// One view handed to a detector. The pointers are borrowed for the call.
// instance and instance_category are ground truth: only the eval side fills
// them, and only the simulated detector reads them.
struct DetectorInput {
  const RgbImage* rgb = nullptr;      // the view's colour image
  const DepthImage* depth = nullptr;  // z-depth (in metres), 0 = no hit
  // the view's camera (intrinsics and pose): the agent knows it too; the
  // simulated detector needs it for angular sizes and to anchor false
  // positives in the world
  const Camera* camera = nullptr;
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
