#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/color_names.hpp"
#include "stegnav/scene/shapes.hpp"
#include "support/mesh_builders.hpp"

namespace stegnav::scene {
namespace {

using test::signed_volume;

constexpr float kCentimetre = 0.01f;

TEST_CASE("shapes: boxes, frustums and ellipsoids are closed, outward and exactly bounded", "[catalog]") {
  TriangleMesh box;
  append_box(&box, {0, 0, 0}, {1, 2, 3}, append_material(&box, "m", Vec3f::Ones()));
  CHECK(box.triangle_count() == 12);
  CHECK(signed_volume(box) == Approx(6.0));

  TriangleMesh cylinder;
  append_cylinder(&cylinder, {0, 0, 0}, Axis::y, 1.0f, 2.0f, 64,
                  append_material(&cylinder, "m", Vec3f::Ones()));
  CHECK(cylinder.triangle_count() == 4 * 64);
  CHECK(signed_volume(cylinder) == Approx(kPi * 2.0).epsilon(0.01));
  CHECK(cylinder.bounds().min_m.isApprox(Vec3f(-1, 0, -1), 1e-5f));
  CHECK(cylinder.bounds().max_m.isApprox(Vec3f(1, 2, 1), 1e-5f));

  // along z: the bounds are the disc's in x and y
  TriangleMesh disc;
  append_frustum(&disc, {0, 1, 0}, Axis::z, 0.5f, 0.25f, 0.1f, 16,
                 append_material(&disc, "m", Vec3f::Ones()));
  CHECK(signed_volume(disc) > 0.0);
  CHECK(disc.bounds().min_m.isApprox(Vec3f(-0.5f, 0.5f, 0.0f), 1e-5f));
  CHECK(disc.bounds().max_m.isApprox(Vec3f(0.5f, 1.5f, 0.1f), 1e-5f));

  TriangleMesh ellipsoid;
  append_ellipsoid(&ellipsoid, {0, 1, 0}, {1, 0.5f, 2}, 32, 16,
                   append_material(&ellipsoid, "m", Vec3f::Ones()));
  CHECK(signed_volume(ellipsoid) == Approx(4.0 / 3.0 * kPi * 1.0).epsilon(0.05));
  CHECK(ellipsoid.bounds().min_m.isApprox(Vec3f(-1, 0.5f, -2), 1e-5f));
  CHECK(ellipsoid.bounds().max_m.isApprox(Vec3f(1, 1.5f, 2), 1e-5f));
  ellipsoid.validate("ellipsoid");
}

TEST_CASE("shapes: new vertices keep UVs and colours consistent", "[catalog]") {
  TriangleMesh mesh;
  mesh.uvs.push_back(Vec2f::Zero());
  mesh.colors.push_back(Vec3f::Ones());
  mesh.positions_m.push_back(Vec3f::Zero());
  append_box(&mesh, {0, 0, 0}, {1, 1, 1}, append_material(&mesh, "m", Vec3f::Ones()));
  CHECK(mesh.uvs.size() == mesh.vertex_count());
  CHECK(mesh.colors.size() == mesh.vertex_count());
  mesh.validate("box");
}

TEST_CASE("primitive catalog: every item is a valid model of its size, on the floor, centred", "[catalog]") {
  const FurnitureCatalog catalog = make_primitive_catalog();
  REQUIRE(catalog.items().size() >= 60);
  for (const CatalogItem& item : catalog.items()) {
    INFO(item.id);
    const TriangleMesh& mesh = catalog.model(item);
    REQUIRE(mesh.triangle_count() > 0);
    REQUIRE_NOTHROW(mesh.validate(item.id));
    const Box3f bounds = mesh.bounds();
    CHECK((bounds.size_m() - item.size_m).cwiseAbs().maxCoeff() < kCentimetre);
    CHECK(std::abs(bounds.min_m.y()) < 1e-4f);
    CHECK(std::abs(bounds.center_m().x()) < 1e-3f);
    CHECK(std::abs(bounds.center_m().z()) < 1e-3f);
    CHECK(signed_volume(mesh) > 0.0);  // the parts wind outwards
    CHECK(item.source == "primitives");
    CHECK(item.model_path.empty());
    CHECK(item.elevation_m >= 0.0f);
  }
}

TEST_CASE("primitive catalog: named parts and a colour name matching the model", "[catalog]") {
  const FurnitureCatalog catalog = make_primitive_catalog();
  const auto& palette = color_palette();
  for (const CatalogItem& item : catalog.items()) {
    INFO(item.id);
    const TriangleMesh& mesh = catalog.model(item);
    for (const Material& material : mesh.materials) {
      CHECK(!material.name.empty());
      CHECK(material.texture == -1);
    }
    CHECK(std::find(palette.begin(), palette.end(), item.color_name) != palette.end());
    CHECK(dominant_color_name(mesh) == item.color_name);
  }
  const CatalogItem* chair = catalog.find("primitives#chair_wood_brown");
  REQUIRE(chair != nullptr);
  std::set<std::string> parts;
  for (const Material& material : catalog.model(*chair).materials) parts.insert(material.name);
  CHECK(parts.count("seat") == 1);
  CHECK(parts.count("leg") == 1);
}

TEST_CASE("primitive catalog: the ObjectNav six and at least 12 more categories, 2+ variants each",
          "[catalog]") {
  const FurnitureCatalog catalog = make_primitive_catalog();
  const std::vector<std::string> categories = catalog.categories();
  for (const char* objectnav : {"chair", "sofa", "bed", "toilet", "tv", "plant"}) {
    INFO(objectnav);
    CHECK(std::count(categories.begin(), categories.end(), objectnav) == 1);
  }
  CHECK(categories.size() >= 18);
  std::map<std::string, std::set<std::string>> colors_of;
  for (const std::string& category : categories) {
    INFO(category);
    const auto items = catalog.items_of(category);
    CHECK(items.size() >= 2);
    for (const CatalogItem* item : items) colors_of[category].insert(item->color_name);
  }
  // most categories offer more than one colour
  const auto multi =
      std::count_if(colors_of.begin(), colors_of.end(), [](const auto& c) { return c.second.size() > 1; });
  CHECK(multi >= static_cast<long>(categories.size()) * 2 / 3);
  WARN("primitive catalog: " << catalog.items().size() << " items in " << categories.size() << " categories");
}

TEST_CASE("colour names: palette decisions", "[catalog]") {
  CHECK(color_name_of({0.95f, 0.95f, 0.95f}) == "white");
  CHECK(color_name_of({0.02f, 0.02f, 0.02f}) == "black");
  CHECK(color_name_of({0.5f, 0.5f, 0.5f}) == "grey");
  CHECK(color_name_of({0.45f, 0.28f, 0.15f}) == "brown");
  CHECK(color_name_of({0.86f, 0.78f, 0.62f}) == "beige");
  CHECK(color_name_of({0.8f, 0.1f, 0.1f}) == "red");
  CHECK(color_name_of({0.95f, 0.5f, 0.1f}) == "orange");
  CHECK(color_name_of({0.9f, 0.85f, 0.15f}) == "yellow");
  CHECK(color_name_of({0.2f, 0.6f, 0.2f}) == "green");
  CHECK(color_name_of({0.1f, 0.2f, 0.8f}) == "blue");
  CHECK(color_name_of({0.5f, 0.2f, 0.6f}) == "purple");
  CHECK(color_name_of({0.95f, 0.6f, 0.7f}) == "pink");
  CHECK(dominant_color_name(TriangleMesh{}) == "");
}

}  // namespace
}  // namespace stegnav::scene
