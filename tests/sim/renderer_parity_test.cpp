// Cross-check of the two renderers: on a furnished room loaded from HM3D-style
// files, Embree (ray casting) and OSMesa (rasterising) see the same depth and
// instances wherever both hit something.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "stegnav/sim/renderer.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::sim {
namespace {

// A 6 m x 5 m room with a ceiling, furniture boxes, a sphere and a textured
// picture on the back wall; one instance per material.
TriangleMesh make_furnished_room() {
  TriangleMesh mesh = test::make_room(6.0f, 5.0f, 2.6f, 0.15f);
  auto piece = [&](const char* name, const Vec3f& color) { return test::add_material(&mesh, name, color); };
  const std::uint32_t table = piece("table", Vec3f(0.55f, 0.35f, 0.2f));
  test::add_box(&mesh, Vec3f(-0.6f, 0.70f, -0.9f), Vec3f(0.6f, 0.75f, -0.1f), table);  // top
  for (float x : {-0.55f, 0.5f}) {
    for (float z : {-0.85f, -0.2f}) test::add_box(&mesh, Vec3f(x, 0.0f, z), Vec3f(x + 0.05f, 0.7f, z + 0.05f), table);
  }
  test::add_box(&mesh, Vec3f(1.6f, 0.0f, -2.5f), Vec3f(3.0f, 0.5f, -0.5f), piece("bed", Vec3f(0.8f, 0.8f, 0.9f)));
  test::add_box(&mesh, Vec3f(-3.0f, 0.0f, 1.2f), Vec3f(-2.4f, 1.9f, 2.3f), piece("cabinet", Vec3f(0.4f, 0.3f, 0.3f)));
  const std::uint32_t chair = piece("chair", Vec3f(0.2f, 0.5f, 0.3f));
  test::add_box(&mesh, Vec3f(-0.3f, 0.0f, 0.1f), Vec3f(0.1f, 0.45f, 0.5f), chair);
  test::add_box(&mesh, Vec3f(-0.3f, 0.45f, 0.45f), Vec3f(0.1f, 0.95f, 0.5f), chair);
  test::add_uv_sphere(&mesh, Vec3f(-1.8f, 0.4f, -1.6f), 0.4f, 24, 12, piece("ball", Vec3f(0.9f, 0.2f, 0.2f)));
  // the picture hangs 1 cm in front of the back wall (z = -2.5), facing +z
  mesh.append(test::make_textured_quad(1.2f, Vec3f(-0.5f, 1.5f, -2.49f), 16));
  return mesh;
}

struct Pose {
  Vec3f position_m;
  double yaw_deg, pitch_deg, hfov_deg;
};

struct Agreement {
  size_t both_hit = 0;    // pixels with a depth in both frames
  size_t agree = 0;       // ... of which depth within 1 cm and the same instance
  size_t one_hit = 0;     // pixels with a depth in only one frame
  size_t rgb_close = 0;   // pixels (of all) whose colours differ by at most 3 levels a channel
  size_t pixels = 0;
  double share() const { return both_hit == 0 ? 0.0 : static_cast<double>(agree) / both_hit; }
};

Agreement compare(const Frame& embree, const Frame& osmesa) {
  Agreement a;
  a.pixels = embree.depth.pixel_count();
  for (size_t i = 0; i < a.pixels; ++i) {
    const float de = embree.depth.data()[i], dm = osmesa.depth.data()[i];
    bool close = true;
    for (int c = 0; c < 3; ++c) close = close && std::abs(embree.rgb.data()[3 * i + c] - osmesa.rgb.data()[3 * i + c]) <= 3;
    a.rgb_close += close ? 1 : 0;
    if ((de > 0.0f) != (dm > 0.0f)) ++a.one_hit;
    if (de <= 0.0f || dm <= 0.0f) continue;
    ++a.both_hit;
    if (std::fabs(de - dm) <= 0.01f && embree.instance.data()[i] == osmesa.instance.data()[i]) ++a.agree;
  }
  return a;
}

// Renders every pose with both renderers and checks that, of the pixels hit
// by both, at least 99 % agree within 1 cm in depth and exactly in instance.
void check_parity(const RayCasterPtr& caster, const std::vector<Pose>& poses) {
  auto embree = make_renderer(RendererKind::embree, caster);
  auto osmesa = make_renderer(RendererKind::osmesa, caster);
  Camera camera;
  camera.intrinsics.width_px = 256;
  camera.intrinsics.height_px = 192;
  Frame a, b;
  for (size_t k = 0; k < poses.size(); ++k) {
    camera.pose.position_m = poses[k].position_m;
    camera.pose.yaw_deg = poses[k].yaw_deg;
    camera.pose.pitch_deg = poses[k].pitch_deg;
    camera.intrinsics.hfov_deg = poses[k].hfov_deg;
    embree->render(camera, &a);
    osmesa->render(camera, &b);
    const Agreement agreement = compare(a, b);
    WARN("pose " << k << " (yaw " << poses[k].yaw_deg << ", pitch " << poses[k].pitch_deg << ", hfov "
                 << poses[k].hfov_deg << "): " << agreement.agree << " of " << agreement.both_hit
                 << " pixels hit by both agree (" << 100.0 * agreement.share() << " %), "
                 << agreement.one_hit << " hit by one only; rgb within 3 levels: "
                 << 100.0 * agreement.rgb_close / agreement.pixels << " %");
    CHECK(agreement.both_hit > agreement.pixels * 9 / 10);  // a closed room: almost all pixels hit
    CHECK(agreement.share() >= 0.99);
    CHECK(agreement.one_hit < agreement.pixels / 100);
  }
}

}  // namespace

TEST_CASE("renderer parity: Embree and OSMesa agree on depth and instances", "[sim]") {
  const TriangleMesh room = make_furnished_room();
  std::vector<std::uint32_t> instance_of_material(room.materials.size());
  std::vector<std::string> categories;
  for (size_t m = 0; m < room.materials.size(); ++m) {
    instance_of_material[m] = static_cast<std::uint32_t>(m + 1);
    categories.push_back(room.materials[m].name);
  }
  test::TempDir dir("stegnav-parity");
  const std::string path = test::write_hm3d_scene(dir.root(), "room", room,
                                                  test::instances_by_material(room, instance_of_material),
                                                  test::make_annotations(categories));
  const SceneAssetPtr scene = load_scene(path);
  REQUIRE(scene->triangle_instance.size() == scene->mesh.triangle_count());
  REQUIRE(scene->mesh.textures.size() == 1);
  const auto caster = std::make_shared<RayCaster>(scene);

  check_parity(caster, {
      {Vec3f(0.0f, 1.25f, 1.8f), 0.0, 0.0, 90.0},       // towards the table and the picture
      {Vec3f(0.8f, 1.25f, 1.2f), 40.0, -30.0, 90.0},    // down onto the table
      {Vec3f(-1.0f, 1.0f, -0.5f), -120.0, 10.0, 120.0}, // wide, towards the bed
      {Vec3f(0.5f, 1.6f, -1.5f), 170.0, -30.0, 120.0},  // wide and down, towards the cabinet
      {Vec3f(-2.5f, 0.6f, 0.0f), -80.0, -5.0, 79.0},    // low, across the room
  });
}

TEST_CASE("renderer parity: on many small triangles, and with most of the scene out of view", "[sim]") {
  // 16 finely tessellated spheres in a room, one instance per material
  auto asset = std::make_shared<SceneAsset>();
  asset->name = "tessellated";
  asset->mesh = test::make_tessellated_scene(60000);
  asset->triangle_instance = test::instances_by_material(asset->mesh, {1, 2, 3, 4, 5, 6, 7});
  asset->bounds = asset->mesh.bounds();
  check_parity(std::make_shared<RayCaster>(asset), {
      {Vec3f(0.0f, 1.25f, 3.6f), 0.0, -15.0, 90.0},    // over all the spheres
      {Vec3f(0.0f, 1.25f, 3.6f), 180.0, 0.0, 90.0},    // at the wall behind: spheres culled
      {Vec3f(-3.5f, 2.5f, -3.5f), -135.0, -30.0, 120.0},  // from a top corner, wide
      {Vec3f(2.0f, 0.6f, 0.0f), 90.0, 0.0, 60.0},      // level with the sphere centres
  });
}

}  // namespace stegnav::sim
