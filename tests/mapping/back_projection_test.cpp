#include "stegnav/mapping/back_projection.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "mapping/synthetic_views.hpp"

namespace stegnav::mapping {
namespace {

// depth image of the floor plane y = 0 seen by `camera` (0 where the ray
// does not go down)
DepthImage floor_depth(const Camera& camera) {
  const int w = camera.intrinsics.width_px, h = camera.intrinsics.height_px;
  DepthImage depth(w, h, 0.0f);
  const Eigen::Matrix3f R = camera.R_world_camera();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const Vec3f dir = R * camera.ray_camera(x, y);
      if (dir.y() < -1e-3f) depth.at(x, y) = -camera.pose.position_m.y() / dir.y();
    }
  }
  return depth;
}

Detection full_frame_detection(int w, int h) {
  Detection d;
  d.category = "floor_patch";
  d.confidence = 1.0f;
  d.box = Box2i{0, 0, w, h};
  d.mask = Mask(w, h, 255);
  return d;
}

}  // namespace

TEST_CASE("back-projection puts the pixels of a known plane on the plane", "[mapping]") {
  // an odd size puts pixel (48, 48)'s centre on the optical axis
  Camera camera = test::level_camera(Vec3f(1.0f, 1.5f, 2.0f), 30.0, 97, 90.0);
  camera.pose.pitch_deg = -30.0;
  const DepthImage depth = floor_depth(camera);
  const Detection detection = full_frame_detection(97, 97);
  BackProjectionConfig config;
  config.stride_px = 1;
  config.max_depth_m = 100.0f;
  config.depth_window_m = 100.0f;
  const DetectionPoints points = back_project_detection(camera, depth, detection, config);
  REQUIRE(points.points_m.size() > 97 * 97 / 2);
  CHECK(points.mask_area_px == 97 * 97);
  for (const Vec3f& p : points.points_m) REQUIRE(std::abs(p.y()) < 0.01f);
  // the centre pixel lies on the optical axis: 1.5 / sin(30 deg) = 3 m away
  const float d = depth.at(48, 48);
  const Vec3f centre = back_project_pixel(camera, 48, 48, d);
  const Vec3f expected = camera.pose.position_m + 3.0f * camera.forward_world();
  CHECK((centre - expected).norm() < 0.01f);
  CHECK(std::abs(centre.y()) < 0.01f);
}

TEST_CASE("back-projection of a fronto-parallel plane keeps its z-depth", "[mapping]") {
  const Camera camera = test::level_camera(Vec3f(-2.0f, 1.0f, 0.5f), -70.0, 64, 100.0);
  const DepthImage depth(64, 64, 2.5f);
  BackProjectionConfig config;
  config.stride_px = 1;
  const DetectionPoints points = back_project_detection(camera, depth, full_frame_detection(64, 64), config);
  REQUIRE(points.points_m.size() == 64u * 64u);
  CHECK(points.median_depth_m == Approx(2.5f));
  for (const Vec3f& p : points.points_m) {
    REQUIRE(std::abs((p - camera.pose.position_m).dot(camera.forward_world()) - 2.5f) < 0.01f);
  }
}

TEST_CASE("back-projection drops leaking background, samples by stride and checks sizes", "[mapping]") {
  View view = test::empty_view(test::level_camera(Vec3f(0.0f, 1.0f, 0.0f), 0.0, 64));
  test::add_patch(&view, Box2i{16, 16, 48, 48}, 2.0f, "box", {10, 200, 10});
  // a quarter of the mask sees the wall 6 m behind
  for (int y = 16; y < 48; ++y) {
    for (int x = 16; x < 24; ++x) view.depth.at(x, y) = 8.0f;
  }
  BackProjectionConfig config;
  config.stride_px = 1;
  config.max_depth_m = 10.0f;
  const DetectionPoints all = back_project_detection(view.camera, view.depth, view.detections[0], config);
  CHECK(all.points_m.size() == 24u * 32u);
  const Box3f box = robust_box(all.points_m, 0.0f);
  CHECK(box.size_m().z() < 0.01f);  // only the patch at 2 m is left
  CHECK(box.center_m().z() == Approx(-2.0f).margin(0.01));

  config.stride_px = 2;
  const DetectionPoints sampled = back_project_detection(view.camera, view.depth, view.detections[0], config);
  CHECK(sampled.points_m.size() == 12u * 16u);
  CHECK(sampled.mask_area_px == 32 * 32);

  // a mask that does not match its box is an error
  Detection bad = view.detections[0];
  bad.mask = Mask(5, 5, 255);
  CHECK_THROWS_WITH(back_project_detection(view.camera, view.depth, bad, config),
                    Catch::Contains("mask is 5x5 px, its box 32x32 px"));
}

TEST_CASE("robust box ignores the extreme quantiles", "[mapping]") {
  std::vector<Vec3f> points;
  for (int i = 0; i < 100; ++i) points.push_back(Vec3f(0.01f * i, 0.0f, 0.0f));
  points.push_back(Vec3f(50.0f, 0.0f, 0.0f));  // one outlier
  const Box3f tight = robust_box(points, 0.02f);
  CHECK(tight.max_m.x() < 1.0f);
  CHECK(tight.min_m.x() >= 0.0f);
  const Box3f full = robust_box(points, 0.0f);
  CHECK(full.max_m.x() == Approx(50.0f));
  CHECK(robust_box({}, 0.1f).empty());
}

TEST_CASE("back-projection config rejects bad values naming the field", "[mapping]") {
  BackProjectionConfig config;
  config.max_depth_m = 0.05f;
  CHECK_THROWS_WITH(config.validate("map.json: projection"),
                    Catch::Contains("map.json: projection: max_depth_m = 0.05") && Catch::Contains("> min_depth_m"));
}

}  // namespace stegnav::mapping
