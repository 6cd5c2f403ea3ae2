#include "stegnav/dataset/image_goals.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/dataset/camera_rotation.hpp"

namespace stegnav::dataset {
namespace {

double uniform(std::mt19937_64* rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(*rng); }

// A camera position above the island on one of the rings around the object,
// or nullopt when the navmesh does not lie right under the drawn point.
std::optional<Vec3f> draw_position(const GenerationScene& scene, sim::NavMeshQuery* navmesh, const Vec3f& centre,
                                   const ImageGoalConfig& config, std::mt19937_64* rng) {
  const int k = std::uniform_int_distribution<int>(0, std::max(1, config.ring_directions) - 1)(*rng);
  const double angle = 2.0 * kPi * k / std::max(1, config.ring_directions);
  const size_t ring = std::uniform_int_distribution<size_t>(0, config.ring_radii_m.size() - 1)(*rng);
  const double distance = config.ring_radii_m[ring];
  const Vec3f p(centre.x() + static_cast<float>(distance * std::cos(angle)), centre.y(),
                centre.z() + static_cast<float>(distance * std::sin(angle)));
  // the island's surface right under p, at most 2.5 m under the object centre
  const Vec3f probe(p.x(), centre.y() - 1.0f, p.z());
  const std::optional<Vec3f> floor = navmesh->snap_point(probe, scene.island());
  if (!floor || std::hypot(floor->x() - p.x(), floor->z() - p.z()) > 1e-2f || std::abs(floor->y() - probe.y()) > 1.5f) {
    return std::nullopt;
  }
  const float floor_m = floor->y();
  return Vec3f(p.x(), floor_m + static_cast<float>(uniform(rng, config.min_camera_height_m, config.max_camera_height_m)),
               p.z());
}

Camera draw_camera(const Vec3f& position, const Vec3f& centre, const ImageGoalConfig& config, std::mt19937_64* rng) {
  Camera camera;
  camera.intrinsics.hfov_deg = std::uniform_int_distribution<int>(config.min_hfov_deg, config.max_hfov_deg)(*rng);
  camera.pose.position_m = position;
  const double jitter = config.aim_jitter_deg;
  camera.pose.yaw_deg = wrap_deg(yaw_towards_deg(position, centre) + uniform(rng, -jitter, jitter));
  camera.pose.pitch_deg = std::clamp(pitch_towards_deg(position, centre) + uniform(rng, -jitter, jitter), -80.0, 80.0);
  return camera;
}

// The box's surface area (in square metres): GOAT-Bench's size for the keep line.
double surface_area_m2(const Box3f& box) {
  const Vec3f s = box.size_m();
  return 2.0 * (static_cast<double>(s.x()) * s.y() + static_cast<double>(s.x()) * s.z() + static_cast<double>(s.y()) * s.z());
}

bool qualifies(const ObjectView& view, const Box3f& box, const ImageGoalConfig& config) {
  const double min_frame = config.frame_coverage_at_zero + config.frame_coverage_per_m2 * surface_area_m2(box);
  return view.box_in_frame && view.visible_fraction() > config.min_object_coverage && view.frame_coverage() > min_frame;
}

ImageGoal render_goal(const Camera& camera, const ObjectView& view, const std::string& file, const ImageSink& sink,
                      sim::Renderer* renderer) {
  sim::Frame frame;
  renderer->render(camera, &frame);
  write_rgb_png((std::filesystem::path(sink.content_dir) / file).string(), frame.rgb);
  ImageGoal goal;
  goal.position_m = camera.pose.position_m;
  goal.rotation_xyzw = camera_rotation_xyzw(camera.pose.yaw_deg, camera.pose.pitch_deg);
  goal.hfov_deg = camera.intrinsics.hfov_deg;
  goal.width_px = camera.intrinsics.width_px;
  goal.height_px = camera.intrinsics.height_px;
  goal.frame_coverage = view.frame_coverage();
  goal.object_coverage = view.visible_fraction();
  goal.image_path = file;
  return goal;
}

}  // namespace

std::string file_safe(const std::string& text) {
  std::string safe = text;
  for (char& c : safe) {
    const bool plain = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!plain) c = '_';
  }
  return safe;
}

std::vector<ImageGoal> make_image_goals(const GenerationScene& scene, const SceneGoal& goal,
                                        const ImageGoalConfig& config, const ImageSink& sink,
                                        sim::Renderer* renderer, std::mt19937_64* rng) {
  std::vector<ImageGoal> goals;
  const ObjectVisibility& object = *goal.visibility;
  const Vec3f centre = object.box().center_m();
  sim::NavMeshQuery navmesh(scene.navmesh());
  for (int attempt = 0; attempt < config.tries && static_cast<int>(goals.size()) < config.images_per_instance;
       ++attempt) {
    const std::optional<Vec3f> position = draw_position(scene, &navmesh, centre, config, rng);
    if (!position) continue;
    Camera camera = draw_camera(*position, centre, config, rng);
    // a cheap preview first, then the full image
    camera.intrinsics.width_px = camera.intrinsics.height_px = config.preview_px;
    if (!qualifies(object.measure(camera), object.box(), config)) continue;
    camera.intrinsics.width_px = config.width_px;
    camera.intrinsics.height_px = config.height_px;
    const ObjectView view = object.measure(camera);
    if (!qualifies(view, object.box(), config)) continue;
    if (goals.empty()) {
      std::error_code error;
      std::filesystem::create_directories(std::filesystem::path(sink.content_dir) / sink.relative_dir, error);
      if (error) throw Error(cat(sink.content_dir, "/", sink.relative_dir, ": cannot create folder: ", error.message()));
    }
    const std::string file = cat(sink.relative_dir, "/", file_safe(goal.id.str()), "_", goals.size(), ".png");
    goals.push_back(render_goal(camera, view, file, sink, renderer));
  }
  return goals;
}

}  // namespace stegnav::dataset
