#include <catch2/catch.hpp>

#include "stegnav/core/camera.hpp"
#include "stegnav/core/geometry.hpp"

using namespace stegnav;

TEST_CASE("yaw 0 looks along -z and positive yaw turns left", "[core]") {
  const Vec3f ahead = heading_from_yaw_deg(0.0);
  CHECK(ahead.isApprox(Vec3f(0, 0, -1)));
  const Vec3f left = heading_from_yaw_deg(90.0);
  CHECK(left.isApprox(Vec3f(-1, 0, 0), 1e-5f));
}

TEST_CASE("quaternion and yaw convert both ways", "[core]") {
  for (double yaw : {-170.0, -90.0, -30.0, 0.0, 45.0, 120.0, 179.0}) {
    const Quatf q = quat_from_yaw_deg(yaw);
    CHECK(yaw_deg_from_quat(q) == Approx(yaw).margin(1e-3));
    CHECK((q * Vec3f(0, 0, -1)).isApprox(heading_from_yaw_deg(yaw), 1e-5f));
    const auto xyzw = quat_to_xyzw(q);
    CHECK(quat_from_xyzw(xyzw).isApprox(q));
  }
}

TEST_CASE("GOAT-Bench x-y-z-w rotations give the expected heading", "[core]") {
  // a real GOAT-Bench start_rotation: [0, 0.7071, 0, 0.7071] is a 90 degree left turn
  const Quatf q = quat_from_xyzw({0.0, 0.70710678, 0.0, 0.70710678});
  CHECK(yaw_deg_from_quat(q) == Approx(90.0).margin(1e-3));
}

TEST_CASE("wrap_deg maps into -180..180", "[core]") {
  CHECK(wrap_deg(190.0) == Approx(-170.0));
  CHECK(wrap_deg(-190.0) == Approx(170.0));
  CHECK(wrap_deg(360.0) == Approx(0.0));
}

TEST_CASE("camera intrinsics follow the HFOV", "[core]") {
  CameraIntrinsics intrinsics{256, 128, 90.0};
  CHECK(intrinsics.focal_px() == Approx(128.0));
  intrinsics.hfov_deg = 120.0;
  CHECK(intrinsics.focal_px() == Approx(128.0 / std::tan(deg_to_rad(60.0))));
  Camera camera;
  camera.intrinsics = {256, 256, 90.0};
  // the right edge of the image is 45 degrees off axis at HFOV 90
  const Vec3f edge = camera.ray_camera(255.5, 127.5);  // centre of the last column + half a pixel
  CHECK(edge.x() == Approx(1.0).margin(1e-6));
  CHECK(edge.z() == -1.0f);
}

TEST_CASE("camera intrinsics reject bad values naming the field", "[core]") {
  CameraIntrinsics bad{256, 256, 0.0};
  CHECK_THROWS_WITH(bad.validate(), "camera.hfov_deg = 0: must be in (0, 180)");
  bad = {0, 256, 90.0};
  CHECK_THROWS_WITH(bad.validate(), Catch::Contains("camera.width = 0"));
}

TEST_CASE("camera pitch tilts the optical axis", "[core]") {
  Camera camera;
  camera.pose.pitch_deg = -30.0;
  const Vec3f forward = camera.forward_world();
  CHECK(forward.y() == Approx(-0.5).margin(1e-6));
  CHECK(forward.z() == Approx(-std::sqrt(3.0) / 2.0).margin(1e-6));
  camera.pose.yaw_deg = 90.0;
  CHECK(camera.forward_world().x() == Approx(-std::sqrt(3.0) / 2.0).margin(1e-6));
}
