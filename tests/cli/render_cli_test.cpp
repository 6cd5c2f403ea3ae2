// `stegnav render` and `stegnav bench render` run as a user would run them.
#include <catch2/catch.hpp>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/image_io.hpp"
#include "support/eval_runs.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// A room with a red box (instance 4) straight ahead of a camera at the origin.
std::string write_box_room(const TempDir& dir) {
  TriangleMesh mesh = make_room(6.0f, 6.0f, 3.0f, 0.1f);
  const auto red = add_material(&mesh, "red", Vec3f(1, 0, 0));
  add_box(&mesh, Vec3f(-0.5f, 0, -2.5f), Vec3f(0.5f, 2, -1.5f), red);
  return write_hm3d_scene(dir.root(), "room", mesh, instances_by_material(mesh, {1, 2, 3, 4}),
                          make_annotations({"floor", "wall", "ceiling", "chair"}));
}

}  // namespace

TEST_CASE("render cli: writes RGB, 16-bit depth and instance PNGs and meta.json", "[cli]") {
  const TempDir dir;
  const std::string scene = write_box_room(dir);
  for (const std::string renderer : {"embree", "osmesa"}) {
    const std::string out = dir.path("out-" + renderer);
    const CommandResult result = run_stegnav("render --scene " + shell_quote(scene) +
                                         " --position 0,1,0 --yaw 0 --pitch 0 --width 64 --height 48 --hfov 90"
                                         " --renderer " + renderer + " --out " + shell_quote(out));
    INFO(result.stderr_text);
    REQUIRE(result.exit_code == 0);
    const RgbImage rgb = read_rgb_image(out + "/rgb.png");
    const DepthImage depth = read_depth_png_mm(out + "/depth.png");
    const InstanceImage instance = read_instance_png16(out + "/instance.png");
    CHECK(rgb.width() == 64);
    CHECK(rgb.height() == 48);
    // the box's front face at z = -1.5 straight ahead: 1.5 m of z-depth, instance 4
    CHECK(depth.at(32, 24) == Approx(1.5f).margin(0.002f));
    CHECK(instance.at(32, 24) == 4u);
    CHECK(rgb.at(32, 24, 0) > 150);
    std::ifstream meta_file(out + "/meta.json");
    const nlohmann::json meta = nlohmann::json::parse(meta_file);
    CHECK(meta.at("renderer") == renderer);
    CHECK(meta.at("camera").at("hfov_deg") == 90.0);
    bool chair_seen = false;
    for (const auto& seen : meta.at("visible_instances")) chair_seen |= seen.at("category") == "chair";
    CHECK(chair_seen);
  }
}

TEST_CASE("render cli: bad input is one line naming the problem and exit code 1", "[cli]") {
  const TempDir dir;
  const CommandResult missing =
      run_stegnav("render --scene " + shell_quote(dir.path("none.glb")) + " --position 0,1,0 --yaw 0 --out " +
              shell_quote(dir.path("out")));
  CHECK(missing.exit_code == 1);
  CHECK_THAT(missing.stderr_text, Catch::Contains("none.glb") && Catch::Contains("cannot open file"));
  CHECK(std::count(missing.stderr_text.begin(), missing.stderr_text.end(), '\n') == 1);

  const std::string scene = write_box_room(dir);
  const CommandResult bad_position =
      run_stegnav("render --scene " + shell_quote(scene) + " --position 0,1 --yaw 0 --out " + shell_quote(dir.path("o")));
  CHECK(bad_position.exit_code == 1);
  CHECK_THAT(bad_position.stderr_text, Catch::Contains("--position") && Catch::Contains("x,y,z"));

  const CommandResult typo = run_stegnav("render --scene " + shell_quote(scene) + " --positon 0,1,0 --yaw 0");
  CHECK(typo.exit_code == 1);
  CHECK_THAT(typo.stderr_text, Catch::Contains("--position"));

  CHECK(run_stegnav("render --help").exit_code == 0);
  CHECK(run_stegnav("no-such-command").exit_code == 2);
}

TEST_CASE("bench render cli: one JSON array covering three renderers and two sizes", "[cli]") {
  const TempDir dir;
  const std::string scene = write_box_room(dir);
  const CommandResult result = run_stegnav("bench render --scene " + shell_quote(scene) + " --seconds 0.05 --json");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  const nlohmann::json rows = nlohmann::json::parse(result.stdout_text);
  REQUIRE(rows.is_array());
  CHECK(rows.size() == 6);
  std::set<std::string> renderers;
  for (const auto& row : rows) {
    renderers.insert(row.at("renderer").get<std::string>());
    CHECK(row.at("fps").get<double>() > 0.0);
    CHECK(row.at("mrays_per_s").get<double>() > 0.0);
    CHECK(row.at("triangles").get<int>() > 0);
    CHECK((row.at("width") == 256 || row.at("width") == 640));
  }
  CHECK(renderers == std::set<std::string>{"embree-raw-depth", "embree", "osmesa"});
}

}  // namespace stegnav::test
