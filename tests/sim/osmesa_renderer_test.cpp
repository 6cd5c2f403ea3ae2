// The OSMesa rasterising renderer on small scenes with known answers.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

#include "stegnav/sim/renderer.hpp"
#include "support/mesh_builders.hpp"

namespace stegnav::sim {
namespace {

RayCasterPtr caster_for(TriangleMesh mesh, std::vector<std::uint32_t> triangle_instance = {}) {
  auto asset = std::make_shared<SceneAsset>();
  asset->name = "inline";
  asset->mesh = std::move(mesh);
  asset->triangle_instance = std::move(triangle_instance);
  asset->bounds = asset->mesh.bounds();
  return std::make_shared<RayCaster>(asset);
}

Camera camera_at(const Vec3f& position_m, double yaw_deg = 0.0, double pitch_deg = 0.0, int width_px = 64,
                 int height_px = 48, double hfov_deg = 90.0) {
  Camera camera;
  camera.intrinsics.width_px = width_px;
  camera.intrinsics.height_px = height_px;
  camera.intrinsics.hfov_deg = hfov_deg;
  camera.pose.position_m = position_m;
  camera.pose.yaw_deg = yaw_deg;
  camera.pose.pitch_deg = pitch_deg;
  return camera;
}

// A two-triangle square of side size_m centred on centre_m, facing `normal`.
TriangleMesh facing_square(const Vec3f& center_m, const Vec3f& normal, float size_m) {
  const Vec3f n = normal.normalized();
  const Vec3f helper = std::fabs(n.y()) < 0.9f ? Vec3f::UnitY() : Vec3f::UnitX();
  const Vec3f u = helper.cross(n).normalized() * (0.5f * size_m);
  const Vec3f v = n.cross(u);
  TriangleMesh mesh;
  const std::uint32_t material = test::add_material(&mesh, "square", Vec3f(0.5f, 0.5f, 0.5f));
  test::add_quad(&mesh, center_m - u - v, center_m + u - v, center_m + u + v, center_m - u + v, material);
  return mesh;
}

float max_abs_depth_error(const DepthImage& depth, float expected_m) {
  float worst = 0.0f;
  for (float d : depth.values()) worst = std::max(worst, std::fabs(d - expected_m));
  return worst;
}

}  // namespace

TEST_CASE("osmesa: a plane facing the camera reads its distance everywhere", "[sim]") {
  const Vec3f centre(0.3f, 1.2f, -0.4f);
  for (const auto& [yaw, pitch] : {std::pair{0.0, 0.0}, std::pair{35.0, -20.0}, std::pair{-120.0, 40.0}}) {
    Camera camera = camera_at(centre, yaw, pitch, 80, 60, 100.0);
    const float distance_m = 2.5f;
    const Vec3f forward = camera.forward_world();
    auto renderer = make_renderer(RendererKind::osmesa,
                                  caster_for(facing_square(centre + distance_m * forward, -forward, 50.0f)));
    Frame frame;
    renderer->render(camera, &frame);
    INFO("yaw " << yaw << ", pitch " << pitch);
    REQUIRE(frame.depth.width() == 80);
    REQUIRE(frame.depth.height() == 60);
    CHECK(max_abs_depth_error(frame.depth, distance_m) < 1e-3f);
  }
}

TEST_CASE("osmesa: a floor seen at a pitch has the analytic depth in every row", "[sim]") {
  // rows run top to bottom: a wrong flip would put the floor in the sky
  const Camera camera = camera_at(Vec3f(0.0f, 1.5f, 0.0f), 20.0, -30.0, 96, 72, 90.0);
  RenderConfig config;
  config.max_depth_m = 30.0;
  auto renderer = make_renderer(RendererKind::osmesa,
                                caster_for(test::make_plane(Vec2f(-100.0f, -100.0f), Vec2f(100.0f, 100.0f), 0.0f)),
                                config);
  Frame frame;
  renderer->render(camera, &frame);
  const Eigen::Matrix3f R = camera.R_world_camera();
  int hits = 0;
  float worst = 0.0f;
  for (int y = 0; y < 72; ++y) {
    for (int x = 0; x < 96; ++x) {
      const Vec3f d = R * camera.ray_camera(x, y);
      const float expected = d.y() < 0.0f ? -1.5f / d.y() : 0.0f;
      if (std::fabs(expected - config.max_depth_m) < 0.05f) continue;  // either side of the cut-off
      const float want = expected <= config.max_depth_m ? expected : 0.0f;
      // allow the relative float error of the interpolation at grazing angles
      worst = std::max(worst, std::fabs(frame.depth.at(x, y) - want) / std::max(1.0f, want / 3.0f));
      hits += want > 0.0f ? 1 : 0;
    }
  }
  CHECK(hits > 72 * 96 / 2);
  CHECK(worst < 1e-3f);
}

TEST_CASE("osmesa: where nothing is hit the frame shows the background", "[sim]") {
  RenderConfig config;
  config.background_rgb = Vec3f(0.2f, 0.4f, 0.6f);
  auto renderer = make_renderer(
      RendererKind::osmesa, caster_for(facing_square(Vec3f(0.0f, 0.0f, -3.0f), Vec3f::UnitZ(), 1.0f), {7, 7}),
      config);
  Frame frame;
  renderer->render(camera_at(Vec3f::Zero()), &frame);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{63, 0}, std::pair{0, 47}, std::pair{63, 47}}) {
    INFO("pixel " << x << ", " << y);
    CHECK(frame.depth.at(x, y) == 0.0f);
    CHECK(frame.instance.at(x, y) == 0u);
    CHECK(int{frame.rgb.at(x, y, 0)} == 51);
    CHECK(int{frame.rgb.at(x, y, 1)} == 102);
    CHECK(int{frame.rgb.at(x, y, 2)} == 153);
  }
  // the centre is the square: instance 7, grey times a headlight cosine of 1
  CHECK(frame.instance.at(32, 24) == 7u);
  CHECK(frame.depth.at(32, 24) == Approx(3.0f).margin(1e-4));
  CHECK(int{frame.rgb.at(32, 24, 0)} == Approx(128).margin(1));
}

TEST_CASE("osmesa: two boxes show their own instance ids", "[sim]") {
  TriangleMesh mesh;
  const std::uint32_t material = test::add_material(&mesh, "box", Vec3f(0.7f, 0.7f, 0.7f));
  test::add_box(&mesh, Vec3f(-1.5f, -0.5f, -4.5f), Vec3f(-0.5f, 0.5f, -3.5f), material);  // left
  test::add_box(&mesh, Vec3f(0.5f, -0.5f, -3.5f), Vec3f(1.5f, 0.5f, -2.5f), material);   // right, nearer
  std::vector<std::uint32_t> instances(mesh.triangle_count(), 0);
  std::fill(instances.begin(), instances.begin() + 12, 3u);
  std::fill(instances.begin() + 12, instances.end(), 11u);
  auto renderer = make_renderer(RendererKind::osmesa, caster_for(std::move(mesh), instances));
  Frame frame;
  // 64 x 48 at HFOV 90: f = 32 px; box centres at x = -1 (z -3.5) and +1 (z -2.5)
  renderer->render(camera_at(Vec3f::Zero()), &frame);
  const int left_x = static_cast<int>(32 - 32.0 / 3.5);
  const int right_x = static_cast<int>(32 + 32.0 / 2.5);
  CHECK(frame.instance.at(left_x, 24) == 3u);
  CHECK(frame.depth.at(left_x, 24) == Approx(3.5f).margin(1e-3));
  CHECK(frame.instance.at(right_x, 24) == 11u);
  CHECK(frame.depth.at(right_x, 24) == Approx(2.5f).margin(1e-3));
  CHECK(frame.instance.at(32, 24) == 0u);
  CHECK(frame.instance.at(left_x, 2) == 0u);
}

TEST_CASE("osmesa: a textured quad shows its texture upright, times the base colour", "[sim]") {
  // a 2 m quad at 2 m fills the middle half of a 90-degree view; ambient 1
  // leaves the colours unshaded
  TriangleMesh quad = test::make_textured_quad(2.0f, Vec3f(0.0f, 0.0f, -2.0f), 4);
  RenderConfig config;
  config.ambient = 1.0;
  for (const Vec3f& base : {Vec3f(1.0f, 1.0f, 1.0f), Vec3f(1.0f, 0.6f, 0.2f)}) {
    quad.materials[0].base_color = base;
    auto renderer = make_renderer(RendererKind::osmesa, caster_for(quad), config);
    Frame frame;
    renderer->render(camera_at(Vec3f::Zero(), 0.0, 0.0, 64, 64), &frame);
    // quad spans pixels 16..47 both ways; sample each cell's centre
    for (int row = 0; row < 2; ++row) {
      for (int column = 0; column < 2; ++column) {
        const int x = 24 + 16 * column, y = 24 + 16 * row;
        INFO("cell row " << row << ", column " << column << ", base " << base.transpose());
        for (int c = 0; c < 3; ++c) {
          CHECK(int{frame.rgb.at(x, y, c)} == std::lround(test::kChecker[row][column][c] * base[c]));
        }
      }
    }
  }
}

TEST_CASE("osmesa: UVs outside 0..1 repeat the texture", "[sim]") {
  TriangleMesh quad = test::make_textured_quad(2.0f, Vec3f(0.0f, 0.0f, -2.0f), 4);
  for (Vec2f& uv : quad.uvs) uv = 2.0f * uv - Vec2f(1.0f, 1.0f);  // [-1, 1]: four copies
  RenderConfig config;
  config.ambient = 1.0;
  auto renderer = make_renderer(RendererKind::osmesa, caster_for(quad), config);
  Frame frame;
  renderer->render(camera_at(Vec3f::Zero(), 0.0, 0.0, 64, 64), &frame);
  for (int row = 0; row < 4; ++row) {
    for (int column = 0; column < 4; ++column) {
      const int x = 20 + 8 * column, y = 20 + 8 * row;
      INFO("cell row " << row << ", column " << column);
      CHECK(int{frame.rgb.at(x, y, 0)} == test::kChecker[row % 2][column % 2][0]);
      CHECK(int{frame.rgb.at(x, y, 1)} == test::kChecker[row % 2][column % 2][1]);
    }
  }
}

TEST_CASE("osmesa: the headlight darkens surfaces seen at a slant", "[sim]") {
  RenderConfig config;
  config.ambient = 0.2;
  const Camera camera = camera_at(Vec3f::Zero());
  // the square in the plane x + z = -2, seen from its front and (flipped) its back
  for (const Vec3f& normal : {Vec3f(1.0f, 0.0f, 1.0f), Vec3f(-1.0f, 0.0f, -1.0f)}) {
    TriangleMesh mesh = facing_square(Vec3f(0.0f, 0.0f, -2.0f), normal, 8.0f);
    mesh.materials[0].base_color = Vec3f::Ones();
    auto renderer = make_renderer(RendererKind::osmesa, caster_for(mesh), config);
    Frame frame;
    renderer->render(camera, &frame);
    for (const auto& [x, y] : {std::pair{32, 24}, std::pair{20, 10}, std::pair{45, 40}}) {
      const Vec3f d = camera.ray_camera(x, y).normalized();
      const double cosine = std::fabs(d.dot(normal.normalized()));
      INFO("normal " << normal.transpose() << ", pixel " << x << ", " << y);
      CHECK(int{frame.rgb.at(x, y, 0)} == Approx(255.0 * (0.2 + 0.8 * cosine)).margin(1.0));
    }
  }
}

TEST_CASE("osmesa: min_depth_m lets rays through near surfaces, past max_depth_m depth reads 0", "[sim]") {
  TriangleMesh mesh = facing_square(Vec3f(0.0f, 0.0f, -0.3f), Vec3f::UnitZ(), 4.0f);  // near screen
  mesh.append(facing_square(Vec3f(0.0f, 0.0f, -2.0f), Vec3f::UnitZ(), 40.0f));       // wall
  mesh.append(facing_square(Vec3f(0.0f, 0.0f, -20.0f), Vec3f::UnitZ(), 400.0f));     // far wall
  const std::vector<std::uint32_t> instances = {1, 1, 2, 2, 3, 3};
  RenderConfig config;
  config.min_depth_m = 0.5;
  auto renderer = make_renderer(RendererKind::osmesa, caster_for(mesh, instances), config);
  Frame frame;
  renderer->render(camera_at(Vec3f::Zero()), &frame);
  CHECK(frame.instance.at(32, 24) == 2u);
  CHECK(frame.depth.at(32, 24) == Approx(2.0f).margin(1e-3));

  // as the ray caster: a hit past max_depth_m keeps its instance, only its depth is 0
  renderer->render(camera_at(Vec3f(0.0f, 0.0f, -5.0f)), &frame);
  CHECK(frame.instance.at(32, 24) == 3u);
  CHECK(frame.depth.at(32, 24) == 0.0f);
}

TEST_CASE("osmesa: renderers in different threads render the same frames", "[sim]") {
  TriangleMesh mesh = test::make_room(6.0f, 5.0f, 2.5f, 0.1f);
  const std::uint32_t box = test::add_material(&mesh, "box", Vec3f(0.3f, 0.6f, 0.9f));
  test::add_box(&mesh, Vec3f(0.5f, 0.0f, -2.0f), Vec3f(1.5f, 0.8f, -1.0f), box);
  const RayCasterPtr caster = caster_for(std::move(mesh));
  const Camera camera = camera_at(Vec3f(0.0f, 1.2f, 1.5f), 10.0, -15.0, 96, 64);
  Frame reference;
  make_renderer(RendererKind::osmesa, caster)->render(camera, &reference);

  // made on this thread, used on others, two at once
  auto first = make_renderer(RendererKind::osmesa, caster);
  auto second = make_renderer(RendererKind::osmesa, caster);
  Frame a, b;
  std::thread ta([&] { for (int i = 0; i < 5; ++i) first->render(camera, &a); });
  std::thread tb([&] { for (int i = 0; i < 5; ++i) second->render(camera, &b); });
  ta.join();
  tb.join();
  CHECK(a.depth == reference.depth);
  CHECK(b.depth == reference.depth);
  CHECK(a.instance == reference.instance);
  CHECK(a.rgb == reference.rgb);
  CHECK(b.rgb == reference.rgb);
  // and back on this thread, at another size
  first->render(camera_at(Vec3f(0.0f, 1.2f, 1.5f), 0.0, 0.0, 32, 32), &a);
  CHECK(a.depth.width() == 32);
  CHECK(a.depth.at(16, 16) > 0.0f);
}

TEST_CASE("osmesa: a bad render config is an error naming the field", "[sim]") {
  const RayCasterPtr caster = caster_for(facing_square(Vec3f(0.0f, 0.0f, -2.0f), Vec3f::UnitZ(), 1.0f));
  RenderConfig config;
  config.ambient = 1.5;
  CHECK_THROWS_WITH(make_renderer(RendererKind::osmesa, caster, config),
                    "render.ambient = 1.5: must be in [0, 1]");
  config = RenderConfig{};
  config.max_depth_m = 0.0;
  CHECK_THROWS_WITH(make_renderer(RendererKind::osmesa, caster, config),
                    Catch::Contains("render.max_depth_m = 0"));
}

}  // namespace stegnav::sim
