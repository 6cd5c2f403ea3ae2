// Camera rotations as GOAT-Bench stores them, and where episode files live.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/dataset/camera_rotation.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {

using namespace stegnav::dataset;

TEST_CASE("camera rotation: a real image goal's quaternion is a yaw then a small pitch", "[dataset]") {
  // TEEsavR23oF, goals "..._microwave"[0].image_goals[0]
  const QuatXyzw real = {-0.03576635476051724, 0.38045714933705754, -0.014726972385634954, -0.9239893318220271};
  const CameraPose pose = camera_pose_of(Vec3f::Zero(), real);
  CHECK(pose.pitch_deg == Approx(4.43).margin(0.05));  // a camera at 0.83 m looking up at the microwave
  CHECK(pose.yaw_deg == Approx(-44.8).margin(0.1));
  // and back, up to the quaternion's sign
  const QuatXyzw again = camera_rotation_xyzw(pose.yaw_deg, pose.pitch_deg);
  const double dot = again[0] * real[0] + again[1] * real[1] + again[2] * real[2] + again[3] * real[3];
  CHECK(std::abs(dot) == Approx(1.0).margin(1e-4));
  // a yaw alone is what core's quat_from_yaw_deg gives
  const QuatXyzw yaw = camera_rotation_xyzw(30.0, 0.0);
  CHECK(yaw[1] == Approx(quat_to_xyzw(quat_from_yaw_deg(30.0))[1]));
  CHECK(yaw_towards_deg(Vec3f::Zero(), Vec3f(-1, 0, -1)) == Approx(45.0));
  CHECK(pitch_towards_deg(Vec3f::Zero(), Vec3f(0, 1, -1)) == Approx(45.0));
}

TEST_CASE("split layout: episode files of a folder or a file, scene meshes by scene_id", "[dataset]") {
  const TempDir dir;
  std::filesystem::create_directories(dir.path("split/content"));
  for (const char* name : {"b.json.gz", "a.json", "notes.txt"}) std::ofstream(dir.path(std::string("split/content/") + name));
  const std::vector<std::string> files = episode_files(dir.path("split"));
  REQUIRE(files.size() == 2);
  CHECK(content_scene_name(files[0]) == "a");
  CHECK(content_scene_name(files[1]) == "b");
  CHECK(episode_files(files[1]) == std::vector<std::string>{files[1]});
  CHECK_THROWS_WITH(episode_files(dir.path("nothing")), Catch::Contains("no such file or folder"));

  std::filesystem::create_directories(dir.path("scenes/val/00800-X"));
  std::ofstream(dir.path("scenes/val/00800-X/X.glb"));
  // HM3D's id, with its "hm3d/" prefix and ".basis" infix, finds the generated layout
  CHECK(resolve_scene_mesh(dir.path("scenes"), "hm3d/val//00800-X/X.basis.glb") == dir.path("scenes/val/00800-X/X.glb"));
  CHECK(resolve_scene_mesh(dir.path("scenes/val"), "val/00800-X/X.glb") == dir.path("scenes/val/00800-X/X.glb"));
  CHECK_THROWS_WITH(resolve_scene_mesh(dir.path("scenes"), "val/00801-Y/Y.glb"), Catch::Contains("no mesh found"));
}

}  // namespace stegnav::test
