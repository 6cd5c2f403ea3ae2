// Tests of the test-support scene builders (tests/support/mesh_builders.hpp).
#include "support/mesh_builders.hpp"

#include <catch2/catch.hpp>

#include <map>

#include "stegnav/core/error.hpp"

namespace stegnav::test {
namespace {


Vec3f face_normal(const TriangleMesh& mesh, size_t t) {
  return (triangle_corner(mesh, t, 1) - triangle_corner(mesh, t, 0)).cross(triangle_corner(mesh, t, 2) - triangle_corner(mesh, t, 0));
}

// Signed volume enclosed by triangles first .. first + count - 1 (positive
// when they face outwards).
double signed_volume(const TriangleMesh& mesh, size_t first, size_t count) {
  double volume = 0.0;
  for (size_t t = first; t < first + count; ++t) {
    volume += triangle_corner(mesh, t, 0).cast<double>().dot(
                  triangle_corner(mesh, t, 1).cast<double>().cross(triangle_corner(mesh, t, 2).cast<double>())) / 6.0;
  }
  return volume;
}

// True when every directed edge (by position) is matched by its reverse:
// the surface is closed and consistently oriented.
bool closed_and_oriented(const TriangleMesh& mesh, size_t first, size_t count) {
  std::map<std::array<float, 6>, int> edges;
  for (size_t t = first; t < first + count; ++t) {
    for (int k = 0; k < 3; ++k) {
      const Vec3f a = triangle_corner(mesh, t, k), b = triangle_corner(mesh, t, (k + 1) % 3);
      if (a == b) continue;  // degenerate edge
      ++edges[{a.x(), a.y(), a.z(), b.x(), b.y(), b.z()}];
      --edges[{b.x(), b.y(), b.z(), a.x(), a.y(), a.z()}];
    }
  }
  for (const auto& [edge, balance] : edges) {
    if (balance != 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("mesh builders: a box is closed, outward facing, with 24 vertices", "[scene][support]") {
  TriangleMesh mesh;
  add_material(&mesh, "box", Vec3f::Ones());
  add_box(&mesh, Vec3f(-1, 0, 2), Vec3f(2, 1, 4), 0);
  REQUIRE(mesh.triangle_count() == 12);
  CHECK(mesh.vertex_count() == 24);
  mesh.validate("box");
  CHECK(closed_and_oriented(mesh, 0, 12));
  CHECK(signed_volume(mesh, 0, 12) == Approx(3.0 * 1.0 * 2.0));
  const Vec3f center(0.5f, 0.5f, 3.0f);
  for (size_t t = 0; t < 12; ++t) {
    const Vec3f centroid = (triangle_corner(mesh, t, 0) + triangle_corner(mesh, t, 1) + triangle_corner(mesh, t, 2)) / 3.0f;
    CHECK(face_normal(mesh, t).dot(centroid - center) > 0.0f);
  }
  CHECK(mesh.bounds().min_m == Vec3f(-1, 0, 2));
  CHECK(mesh.bounds().max_m == Vec3f(2, 1, 4));
}

TEST_CASE("mesh builders: boxes and quads carry UVs and colours when the mesh does", "[scene][support]") {
  TriangleMesh mesh = make_textured_quad();
  add_box(&mesh, Vec3f(0, 0, 0), Vec3f(1, 1, 1), 0);
  mesh.validate("quad and box");
  CHECK(mesh.uvs.size() == mesh.vertex_count());
  TriangleMesh colored;
  add_material(&colored, "c", Vec3f::Ones());
  colored.positions_m.push_back(Vec3f::Zero());
  colored.colors.push_back(Vec3f::Zero());
  add_box(&colored, Vec3f(0, 0, 0), Vec3f(1, 1, 1), 0);
  colored.validate("coloured box");
  CHECK(colored.colors.back() == Vec3f::Ones());
}

TEST_CASE("mesh builders: a plane faces up", "[scene][support]") {
  const TriangleMesh plane = make_plane(Vec2f(-1, -2), Vec2f(3, 2), 0.5f, 4);
  REQUIRE(plane.triangle_count() == 2 * 16);
  plane.validate("plane");
  for (size_t t = 0; t < plane.triangle_count(); ++t) {
    CHECK(face_normal(plane, t).normalized().isApprox(Vec3f::UnitY()));
  }
  CHECK(plane.bounds().min_m.isApprox(Vec3f(-1, 0.5f, -2)));
  CHECK(plane.bounds().max_m.isApprox(Vec3f(3, 0.5f, 2)));
}

TEST_CASE("mesh builders: a UV sphere is closed and outward facing", "[scene][support]") {
  TriangleMesh mesh;
  add_material(&mesh, "ball", Vec3f::Ones());
  add_uv_sphere(&mesh, Vec3f(1, 2, 3), 0.5f, 32, 16, 0);
  REQUIRE(mesh.triangle_count() == 32 * (2 * 16 - 2));
  mesh.validate("sphere");
  CHECK(closed_and_oriented(mesh, 0, mesh.triangle_count()));
  const double volume = signed_volume(mesh, 0, mesh.triangle_count());
  CHECK(volume == Approx(4.0 / 3.0 * kPi * 0.125).epsilon(0.03));
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f centroid = (triangle_corner(mesh, t, 0) + triangle_corner(mesh, t, 1) + triangle_corner(mesh, t, 2)) / 3.0f;
    CHECK(face_normal(mesh, t).dot(centroid - Vec3f(1, 2, 3)) > 0.0f);
  }
}

TEST_CASE("mesh builders: a room is boxes around its interior", "[scene][support]") {
  const TriangleMesh room = make_room(4.0f, 3.0f, 2.5f, 0.1f);
  REQUIRE(room.triangle_count() == 72);
  room.validate("room");
  CHECK(room.materials.size() == 3);
  CHECK(room.materials[kRoomCeilingMaterial].name == "ceiling");
  CHECK(room.bounds().min_m.isApprox(Vec3f(-2.1f, -0.1f, -1.6f)));
  CHECK(room.bounds().max_m.isApprox(Vec3f(2.1f, 2.6f, 1.6f)));
  for (size_t box = 0; box < 6; ++box) {
    CHECK(closed_and_oriented(room, 12 * box, 12));
    CHECK(signed_volume(room, 12 * box, 12) > 0.0);
  }
  // the floor's top face is at y = 0 facing up, under the whole interior
  bool floor_top = false;
  for (size_t t = 0; t < 12; ++t) {
    if (face_normal(room, t).normalized().isApprox(Vec3f::UnitY()) && triangle_corner(room, t, 0).y() == 0.0f) {
      floor_top = true;
    }
  }
  CHECK(floor_top);
  const TriangleMesh open = make_room(4.0f, 3.0f, 2.5f, 0.1f, Ceiling::none);
  CHECK(open.triangle_count() == 60);
  CHECK(open.materials.size() == 2);
  CHECK(open.bounds().max_m.y() == Approx(2.5f));
}

TEST_CASE("mesh builders: the textured quad shows the checker upright", "[scene][support]") {
  const TriangleMesh quad = make_textured_quad(2.0f, Vec3f(0, 1, -3), 4);
  quad.validate("quad");
  REQUIRE(quad.triangle_count() == 2);
  for (size_t t = 0; t < 2; ++t) CHECK(face_normal(quad, t).normalized().isApprox(Vec3f::UnitZ()));
  // uv (0, 0), the image's top-left, is at the quad's (-x, +y) corner
  for (size_t v = 0; v < 4; ++v) {
    const Vec3f p = quad.positions_m[v];
    CHECK(quad.uvs[v].x() == (p.x() > 0.0f ? 1.0f : 0.0f));
    CHECK(quad.uvs[v].y() == (p.y() > 1.0f ? 0.0f : 1.0f));
  }
  const RgbImage image = quad.textures.at(quad.materials[0].texture).image;
  REQUIRE(image.width() == 8);
  CHECK(image.at(0, 0, 0) == 255);  // top-left red
  CHECK(image.at(7, 0, 1) == 255);  // top-right green
  CHECK(image.at(0, 7, 2) == 255);  // bottom-left blue
  CHECK(image.at(0, 7, 0) == 0);
  CHECK(image.at(7, 7, 0) == 255);  // bottom-right white
  CHECK(image.at(7, 7, 2) == 255);
}

TEST_CASE("mesh builders: the tessellated scene meets its triangle budget", "[scene][support]") {
  for (size_t wanted : {size_t{0}, size_t{1000}, size_t{100000}}) {
    const TriangleMesh mesh = make_tessellated_scene(wanted);
    mesh.validate("tessellated scene");
    CHECK(mesh.triangle_count() >= wanted);
    if (wanted >= 100000) CHECK(mesh.triangle_count() < wanted * 11 / 10);
  }
  const TriangleMesh a = make_tessellated_scene(20000), b = make_tessellated_scene(20000);
  CHECK(a.positions_m == b.positions_m);
  CHECK(a.indices == b.indices);
}

TEST_CASE("L corridor: geometry", "[scene][support]") {
  const LCorridorSpec spec;
  const TriangleMesh mesh = make_l_corridor(spec);
  REQUIRE(mesh.triangle_count() == 96);
  mesh.validate("corridor");
  for (size_t box = 0; box < 8; ++box) CHECK(closed_and_oriented(mesh, 12 * box, 12));
  CHECK(mesh.bounds().min_m.isApprox(Vec3f(-0.1f, -0.1f, -0.1f)));
  CHECK(mesh.bounds().max_m.isApprox(Vec3f(4.1f, 2.5f, 3.1f)));
  CHECK(l_corridor_start_m(spec, 0.5f).isApprox(Vec3f(0.5f, 0.0f, 0.5f)));
  CHECK(l_corridor_goal_m(spec, 0.5f).isApprox(Vec3f(3.5f, 0.0f, 2.5f)));
  CHECK_THROWS_AS(make_l_corridor(LCorridorSpec{1.0f, 0.5f}), Error);
}

TEST_CASE("L corridor: analytic geodesic", "[scene][support]") {
  const LCorridorSpec spec;  // W = 1, A = 4, B = 3: corner C = (3, 1)
  const Vec3f start = l_corridor_start_m(spec, 0.5f), goal = l_corridor_goal_m(spec, 0.5f);
  // r = 0: straight to the corner and on
  const double via_corner = std::hypot(2.5, 0.5) + std::hypot(0.5, 1.5);
  CHECK(l_corridor_geodesic_m(spec, start, goal, 0.0) == Approx(via_corner));
  // tangents along the axes: start on z = W - r, goal on x = cx + r
  const double r = 0.2;
  const Vec3f hug_start(0.5f, 0.0f, 0.8f), hug_goal(3.2f, 0.0f, 2.5f);
  CHECK(l_corridor_geodesic_m(spec, hug_start, hug_goal, r) ==
        Approx(2.5 + 0.5 * kPi * r + 1.5).epsilon(1e-5));
  // a larger radius only makes the path longer
  const double shortest = l_corridor_geodesic_m(spec, start, goal, 0.0);
  CHECK(l_corridor_geodesic_m(spec, start, goal, 0.18) > shortest);
  // near the corner the straight line clears it
  const Vec3f near_start(2.9f, 0.0f, 0.5f), near_goal(3.5f, 0.0f, 1.1f);
  CHECK(l_corridor_geodesic_m(spec, near_start, near_goal, 0.1) == Approx(std::hypot(0.6, 0.6)));
  CHECK_THROWS_AS(l_corridor_geodesic_m(spec, goal, start, 0.1), Error);
  CHECK_THROWS_AS(l_corridor_geodesic_m(spec, Vec3f(0.05f, 0, 0.5f), goal, 0.1), Error);
}

}  // namespace stegnav::test
