#include "embree_scene.hpp"

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "stegnav/core/error.hpp"
#include "stegnav/core/log.hpp"

namespace stegnav::sim {
namespace {

void on_device_error(void* /*user*/, RTCError code, const char* message) {
  // Embree reports through this one callback; an error here is a bug or an
  // exhausted resource, never bad user input that we could name.
  log_message(LogLevel::error, cat("embree error ", static_cast<int>(code), ": ",
                                   message != nullptr ? message : ""));
}

}  // namespace

void set_ftz_daz() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

EmbreeScene::EmbreeScene(const TriangleMesh& mesh, const std::string& what, RTCBuildQuality quality) {
  if (mesh.triangle_count() == 0) throw Error(cat(what, ": mesh has no triangles"));
  // STEGNAV_EMBREE_CONFIG adds Embree device options (e.g. "isa=avx2") for experiments
  const char* extra = std::getenv("STEGNAV_EMBREE_CONFIG");
  const std::string device_config = std::string("verbose=0") + (extra != nullptr ? std::string(",") + extra : "");
  device_ = rtcNewDevice(device_config.c_str());
  if (device_ == nullptr) throw Error("cannot create an Embree device");
  rtcSetDeviceErrorFunction(device_, on_device_error, nullptr);

  scene_ = rtcNewScene(device_);
  rtcSetSceneBuildQuality(scene_, quality);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_NONE);

  RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
  // vertex buffer: Embree may read 16 bytes from the last vertex, so the new
  // buffer it allocates is padded by itself
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.vertex_count()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangle_count()));
  STEGNAV_CHECK(vertices != nullptr && indices != nullptr, "embree buffer allocation failed");
  for (size_t i = 0; i < mesh.vertex_count(); ++i) {
    std::memcpy(vertices + 3 * i, mesh.positions_m[i].data(), 3 * sizeof(float));
  }
  std::memcpy(indices, mesh.indices.data(), mesh.indices.size() * sizeof(unsigned));
  rtcSetGeometryMask(geometry, 0xFFFFFFFFu);
  rtcCommitGeometry(geometry);
  rtcAttachGeometryByID(scene_, geometry, 0);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(scene_);
}

EmbreeScene::~EmbreeScene() {
  if (scene_ != nullptr) rtcReleaseScene(scene_);
  if (device_ != nullptr) rtcReleaseDevice(device_);
}

}  // namespace stegnav::sim
