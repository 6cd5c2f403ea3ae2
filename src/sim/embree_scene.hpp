#pragma once
// Private to src/sim: RAII ownership of an Embree device and a committed
// scene holding one triangle geometry (geometry id 0) for a mesh.
#include <embree3/rtcore.h>

#include <string>

#include "stegnav/core/mesh.hpp"

namespace stegnav::sim {

class EmbreeScene {
 public:
  // `what` names the mesh in errors.
  EmbreeScene(const TriangleMesh& mesh, const std::string& what,
              RTCBuildQuality quality = RTC_BUILD_QUALITY_HIGH);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  RTCDevice device() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

// Flush denormals to zero on the calling thread, as Embree recommends for
// every thread that traces rays.
void set_ftz_daz();

}  // namespace stegnav::sim
