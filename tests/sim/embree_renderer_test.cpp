#include <catch2/catch.hpp>

#include <cmath>

#include "stegnav/scene/glb_writer.hpp"
#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;

namespace {

sim::RayCasterPtr caster_for(const TriangleMesh& mesh, const test::TempDir& dir, const std::string& name) {
  const std::string path = dir.path(name + ".glb");
  scene::write_glb(path, mesh);
  return std::make_shared<const sim::RayCaster>(sim::load_scene(path));
}

Camera looking_along_minus_z(int width, int height, double hfov_deg, const Vec3f& position) {
  Camera camera;
  camera.intrinsics = {width, height, hfov_deg};
  camera.pose.position_m = position;
  return camera;
}

}  // namespace

TEST_CASE("depth of a plane at a known distance is exact to 1 mm", "[sim]") {
  test::TempDir dir;
  // a 20 m wall at z = -3 facing +z
  TriangleMesh wall;
  const auto material = test::add_material(&wall, "wall", Vec3f(0.8f, 0.8f, 0.8f));
  test::add_quad(&wall, Vec3f(-10, -10, -3), Vec3f(10, -10, -3), Vec3f(10, 10, -3), Vec3f(-10, 10, -3), material);
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster_for(wall, dir, "wall"));
  sim::Frame frame;
  renderer->render(looking_along_minus_z(64, 48, 90.0, Vec3f(0, 0, 0)), &frame);
  double worst = 0.0;
  for (float d : frame.depth.values()) worst = std::max(worst, std::fabs(d - 3.0));
  CHECK(worst < 1e-3);  // z-depth, not ray length: the same at the image corners
}

TEST_CASE("the HFOV sets where an edge falls in the image", "[sim]") {
  test::TempDir dir;
  // a wall covering x >= 1 at z = -2: at HFOV 90 from the origin, x = 1 at depth 2
  // projects to u = cx + f * 1 / 2 = 0.75 W
  TriangleMesh wall;
  const auto material = test::add_material(&wall, "wall", Vec3f(1, 1, 1));
  test::add_quad(&wall, Vec3f(1, -5, -2), Vec3f(9, -5, -2), Vec3f(9, 5, -2), Vec3f(1, 5, -2), material);
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster_for(wall, dir, "edge"));
  sim::Frame frame;
  for (double hfov : {60.0, 90.0, 120.0}) {
    const int width = 200;
    renderer->render(looking_along_minus_z(width, 100, hfov, Vec3f(0, 0, 0)), &frame);
    const double f = 0.5 * width / std::tan(0.5 * hfov * 3.14159265358979 / 180.0);
    const double expected_u = 0.5 * width + f * 1.0 / 2.0;
    int first_hit = -1;
    for (int x = 0; x < width && first_hit < 0; ++x) {
      if (frame.depth.at(x, 50) > 0.0f) first_hit = x;
    }
    INFO("hfov " << hfov);
    CHECK(std::fabs(first_hit - expected_u) <= 1.0);
  }
}

TEST_CASE("nothing hit reads depth 0, instance 0 and the background colour", "[sim]") {
  test::TempDir dir;
  TriangleMesh wall;
  const auto material = test::add_material(&wall, "wall", Vec3f(1, 1, 1));
  test::add_quad(&wall, Vec3f(-1, -1, -3), Vec3f(1, -1, -3), Vec3f(1, 1, -3), Vec3f(-1, 1, -3), material);
  auto caster = caster_for(wall, dir, "small");
  sim::RenderConfig config;
  config.background_rgb = Vec3f(0, 1, 0);
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster, config);
  sim::Frame frame;
  renderer->render(looking_along_minus_z(32, 32, 120.0, Vec3f(0, 0, 0)), &frame);
  CHECK(frame.depth.at(0, 0) == 0.0f);
  CHECK(frame.instance.at(0, 0) == 0u);
  CHECK(frame.rgb.at(0, 0, 1) == 255);
  CHECK(frame.depth.at(16, 16) == Approx(3.0f).margin(1e-3));

  // beyond max range: depth 0, but colour still seen
  config.max_depth_m = 2.0;
  auto near_renderer = sim::make_renderer(sim::RendererKind::embree, caster, config);
  near_renderer->render(looking_along_minus_z(32, 32, 120.0, Vec3f(0, 0, 0)), &frame);
  CHECK(frame.depth.at(16, 16) == 0.0f);
  CHECK(frame.rgb.at(16, 16, 0) > 200);
}

TEST_CASE("every pixel of an odd-sized frame gets its depth, instance and headlight shade", "[sim]") {
  // 37 x 23 leaves partial 4 x 4 packets on the right and bottom edges
  test::TempDir dir;
  TriangleMesh wall;
  const auto material = test::add_material(&wall, "wall", Vec3f(0.5f, 1.0f, 0.25f));
  test::add_quad(&wall, Vec3f(-20, -20, -3), Vec3f(20, -20, -3), Vec3f(20, 20, -3), Vec3f(-20, 20, -3), material);
  const std::string path = test::write_hm3d_scene(dir.root(), "odd", wall, test::instances_by_material(wall, {1}),
                                                  test::make_annotations({"wall"}));
  auto caster = std::make_shared<const sim::RayCaster>(sim::load_scene(path));
  sim::RenderConfig config;
  config.ambient = 0.2;
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster, config);
  sim::Frame frame;
  const int width = 37, height = 23;
  const Camera camera = looking_along_minus_z(width, height, 100.0, Vec3f(0, 0, 0));
  renderer->render(camera, &frame);
  const double f = camera.intrinsics.focal_px();
  int wrong = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      // the wall's normal is the optical axis: the cosine to the ray (a, b, -1)
      const double a = (x + 0.5 - 0.5 * width) / f, b = (y + 0.5 - 0.5 * height) / f;
      const double light = 0.2 + 0.8 / std::sqrt(a * a + b * b + 1.0);
      const double base[3] = {0.5, 1.0, 0.25};
      bool ok = std::fabs(frame.depth.at(x, y) - 3.0) < 1e-3 && frame.instance.at(x, y) == 1u;
      for (int c = 0; c < 3; ++c) ok = ok && std::abs(frame.rgb.at(x, y, c) - std::lround(255.0 * base[c] * light)) <= 1;
      if (!ok) ++wrong;
    }
  }
  CHECK(wrong == 0);
}

TEST_CASE("instance ids come from the semantic pair", "[sim]") {
  test::TempDir dir;
  TriangleMesh mesh = test::make_room(8.0f, 8.0f, 3.0f, 0.1f);
  const auto red = test::add_material(&mesh, "red", Vec3f(1, 0, 0));
  const auto blue = test::add_material(&mesh, "blue", Vec3f(0, 0, 1));
  test::add_box(&mesh, Vec3f(-2, 0, -3), Vec3f(-1, 2, -2), red);
  test::add_box(&mesh, Vec3f(1, 0, -3), Vec3f(2, 2, -2), blue);
  const auto annotations = test::make_annotations({"floor", "wall", "ceiling", "chair", "sofa"});
  const std::string path = test::write_hm3d_scene(dir.root(), "pair", mesh,
                                                  test::instances_by_material(mesh, {1, 2, 3, 4, 5}), annotations);
  auto caster = std::make_shared<const sim::RayCaster>(sim::load_scene(path));
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster);
  sim::Frame frame;
  renderer->render(looking_along_minus_z(160, 120, 90.0, Vec3f(0, 1, 0)), &frame);
  // box centres at x = -1.5 and 1.5, front faces at z = -2, camera at height 1
  const double f = 80.0;
  const int left_u = static_cast<int>(80 - f * 1.5 / 2.0), right_u = static_cast<int>(80 + f * 1.5 / 2.0);
  CHECK(frame.instance.at(left_u, 60) == 4u);
  CHECK(frame.instance.at(right_u, 60) == 5u);
  CHECK(frame.rgb.at(left_u, 60, 0) > 150);
  CHECK(frame.rgb.at(left_u, 60, 2) == 0);
  CHECK(frame.rgb.at(right_u, 60, 2) > 150);
  CHECK(frame.instance.at(80, 60) == 2u);   // the far wall between the boxes
  CHECK(frame.instance.at(80, 119) == 1u);  // the floor at the bottom edge
}

TEST_CASE("textures are sampled by UV the right way up", "[sim]") {
  test::TempDir dir;
  // a 1 m checker quad at z = -1 facing the camera, filling the middle of the view
  const TriangleMesh quad = test::make_textured_quad(1.0f, Vec3f(0, 0, -1), 8);
  auto caster = caster_for(quad, dir, "checker");
  sim::RenderConfig config;
  config.ambient = 1.0;  // no shading: texel colours exactly
  auto renderer = sim::make_renderer(sim::RendererKind::embree, caster, config);
  sim::Frame frame;
  renderer->render(looking_along_minus_z(100, 100, 90.0, Vec3f(0, 0, 0)), &frame);
  // at HFOV 90 and depth 1 the quad spans the middle half: pixels 25..75
  auto rgb = [&](int x, int y) {
    return std::array<int, 3>{frame.rgb.at(x, y, 0), frame.rgb.at(x, y, 1), frame.rgb.at(x, y, 2)};
  };
  CHECK(rgb(35, 35) == std::array<int, 3>{255, 0, 0});      // top-left: red
  CHECK(rgb(65, 35) == std::array<int, 3>{0, 255, 0});      // top-right: green
  CHECK(rgb(35, 65) == std::array<int, 3>{0, 0, 255});      // bottom-left: blue
  CHECK(rgb(65, 65) == std::array<int, 3>{255, 255, 255});  // bottom-right: white
}

TEST_CASE("the raw-depth renderer gives the same depth as the full renderer", "[sim]") {
  test::TempDir dir;
  auto caster = caster_for(test::make_tessellated_scene(5000), dir, "spheres");
  auto full = sim::make_renderer(sim::RendererKind::embree, caster);
  auto raw = sim::make_renderer(sim::RendererKind::embree_raw_depth, caster);
  Camera camera = looking_along_minus_z(96, 64, 100.0, Vec3f(0.3f, 1.5f, 3.5f));
  camera.pose.pitch_deg = -30.0;
  sim::Frame a, b;
  full->render(camera, &a);
  raw->render(camera, &b);
  CHECK(a.depth == b.depth);
  CHECK(b.rgb.empty());
}

TEST_CASE("single-threaded and multi-threaded rendering agree exactly", "[sim]") {
  test::TempDir dir;
  auto caster = caster_for(test::make_tessellated_scene(5000), dir, "spheres");
  sim::RenderConfig one;
  one.threads = 1;
  auto serial = sim::make_renderer(sim::RendererKind::embree, caster, one);
  auto parallel = sim::make_renderer(sim::RendererKind::embree, caster);
  Camera camera = looking_along_minus_z(101, 67, 90.0, Vec3f(0, 1.5f, 3.0f));  // odd sizes: partial packets
  camera.pose.yaw_deg = 20.0;
  sim::Frame a, b;
  serial->render(camera, &a);
  parallel->render(camera, &b);
  CHECK(a.depth == b.depth);
  CHECK(a.rgb == b.rgb);
  CHECK(a.instance == b.instance);
}
