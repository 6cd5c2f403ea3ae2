#include "stegnav/scene/catalog.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "support/temp_dir.hpp"
#include "support/eval_runs.hpp"
#include "support/mesh_builders.hpp"

namespace stegnav::scene {
namespace {

using test::signed_volume;

using test::write_text;

namespace fs = std::filesystem;

// An OBJ box from min to max with its MTL and texture beside it: the top
// face (+y) has material "wood" (a 4 x 4 brown texture), the others "paint"
// (red). Faces wind outwards.
void write_box_obj(const std::string& dir, const std::string& name, const Vec3f& lo, const Vec3f& hi) {
  std::ostringstream obj;
  obj << "# test box\nmtllib " << name << ".mtl\n";
  for (int k = 0; k < 8; ++k) {
    // 1..8: (x0 y0 z0) (x1 y0 z0) (x1 y1 z0) (x0 y1 z0), then the same at z1
    const bool x1 = k % 4 == 1 || k % 4 == 2, y1 = k % 4 >= 2, z1 = k >= 4;
    obj << "v " << (x1 ? hi.x() : lo.x()) << " " << (y1 ? hi.y() : lo.y()) << " " << (z1 ? hi.z() : lo.z())
        << "\n";
  }
  obj << "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n";
  obj << "usemtl paint\n";
  for (const char* face : {"1 4 3 2", "5 6 7 8", "1 5 8 4", "2 3 7 6", "1 2 6 5"}) {
    std::istringstream in(face);
    obj << "f";
    for (int k = 1, v = 0; in >> v; ++k) obj << " " << v << "/" << k;
    obj << "\n";
  }
  obj << "usemtl wood\nf 4/1 8/2 7/3 3/4\n";
  write_text(dir + "/" + name + ".obj", obj.str());
  write_text(dir + "/" + name + ".mtl",
             "newmtl paint\nKd 0.8 0.1 0.1\n\nnewmtl wood\nKd 1 1 1\nmap_Kd " + name + "_wood.png\n");
  write_rgb_png(dir + "/" + name + "_wood.png", RgbImage(4, 4, 0));
}

int material_named(const TriangleMesh& mesh, const std::string& name) {
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    if (mesh.materials[m].name == name) return static_cast<int>(m);
  }
  return -1;
}

CatalogItem box_item(const std::string& id, const std::string& model_path, const Vec3f& size_m) {
  CatalogItem item;
  item.id = id;
  item.name = id;
  item.category = "cabinet";
  item.source = "test";
  item.model_path = model_path;
  item.size_m = size_m;
  return item;
}

TEST_CASE("catalog: an OBJ + MTL model is centred, scaled to the catalog size, textures kept", "[catalog]") {
  test::TempDir dir;
  write_box_obj(dir.root(), "box", {1, 1, 1}, {3, 2, 5});
  const FurnitureCatalog catalog({box_item("box", dir.path("box.obj"), {0.5f, 1.0f, 2.0f})});
  const TriangleMesh& mesh = catalog.model(catalog.items()[0]);
  CHECK(mesh.triangle_count() == 12);
  CHECK(mesh.bounds().min_m.isApprox(Vec3f(-0.25f, 0.0f, -1.0f), 1e-5f));
  CHECK(mesh.bounds().max_m.isApprox(Vec3f(0.25f, 1.0f, 1.0f), 1e-5f));
  CHECK(signed_volume(mesh) == Approx(1.0));
  // the texture and both materials survive
  REQUIRE(mesh.textures.size() == 1);
  CHECK(mesh.textures[0].image.width() == 4);
  CHECK(mesh.uvs.size() == mesh.vertex_count());
  const int wood = material_named(mesh, "wood"), paint = material_named(mesh, "paint");
  REQUIRE(wood >= 0);
  REQUIRE(paint >= 0);
  CHECK(mesh.materials[wood].texture == 0);
  CHECK(mesh.materials[paint].base_color.isApprox(Vec3f(0.8f, 0.1f, 0.1f), 1e-4f));
  // cached: the same mesh object every time
  CHECK(&catalog.model(catalog.items()[0]) == &mesh);
  CHECK(&catalog.model(box_item("box", "", Vec3f::Ones())) == &mesh);  // found by id
}

TEST_CASE("catalog: threads asking for the same model share one load", "[catalog]") {
  test::TempDir dir;
  write_box_obj(dir.root(), "box", {0, 0, 0}, {1, 1, 1});
  const FurnitureCatalog catalog({box_item("box", dir.path("box.obj"), Vec3f::Ones())});
  std::vector<const TriangleMesh*> seen(8, nullptr);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < seen.size(); ++t) {
    threads.emplace_back([&, t] { seen[t] = &catalog.model(catalog.items()[0]); });
  }
  for (std::thread& thread : threads) thread.join();
  for (const TriangleMesh* mesh : seen) CHECK(mesh == seen[0]);
  CHECK(seen[0]->triangle_count() == 12);
}

TEST_CASE("catalog: modelRotation turns the model before sizing; a mirror keeps faces outward", "[catalog]") {
  test::TempDir dir;
  write_box_obj(dir.root(), "box", {0, 0, 0}, {2, 1, 4});
  CatalogItem item = box_item("rotated", dir.path("box.obj"), {1.0f, 2.0f, 0.5f});
  // Sweet Home 3D's z-up fix "1 0 0 0 0 1 0 -1 0": (x, y, z) -> (x, z, -y)
  item.model_rotation << 1, 0, 0, 0, 0, 1, 0, -1, 0;
  CatalogItem mirrored = box_item("mirrored", dir.path("box.obj"), {1.0f, 1.0f, 1.0f});
  mirrored.model_rotation = Vec3f(-1, 1, 1).asDiagonal();
  const FurnitureCatalog catalog({item, mirrored});

  const TriangleMesh& mesh = catalog.model(catalog.items()[0]);
  CHECK(mesh.bounds().size_m().isApprox(Vec3f(1.0f, 2.0f, 0.5f), 1e-5f));
  CHECK(signed_volume(mesh) == Approx(1.0));
  // the file's top face (+y) is now the back (-z)
  const int wood = material_named(mesh, "wood");
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    if (static_cast<int>(mesh.triangle_material[t]) != wood) continue;
    for (int k = 0; k < 3; ++k) CHECK(mesh.positions_m[mesh.indices[3 * t + k]].z() == Approx(-0.25f));
  }
  CHECK(signed_volume(catalog.model(catalog.items()[1])) == Approx(1.0));
}

TEST_CASE("catalog: a model that cannot load is an error naming the file, every time", "[catalog]") {
  test::TempDir dir;
  write_text(dir.path("broken.obj"), "this is not an obj file\n");
  const FurnitureCatalog catalog({box_item("missing", dir.path("missing.obj"), Vec3f::Ones()),
                                  box_item("broken", dir.path("broken.obj"), Vec3f::Ones())});
  for (int attempt = 0; attempt < 2; ++attempt) {
    CHECK_THROWS_WITH(catalog.model(catalog.items()[0]), Catch::Contains("missing.obj"));
    CHECK_THROWS_AS(catalog.model(catalog.items()[1]), Error);
  }
}

TEST_CASE("catalog: items, categories, lookup, merge and their checks", "[catalog]") {
  CatalogItem a = box_item("a", "/x/a.obj", Vec3f::Ones());
  CatalogItem b = box_item("b", "/x/b.obj", Vec3f::Ones());
  b.category = "bed";
  CatalogItem c = box_item("c", "/x/c.obj", Vec3f::Ones());
  c.category = "";
  const FurnitureCatalog first({a, b});
  const FurnitureCatalog second({c});
  const FurnitureCatalog both = merge(first, second);
  CHECK(both.items().size() == 3);
  CHECK(both.categories() == std::vector<std::string>{"bed", "cabinet"});
  REQUIRE(both.items_of("bed").size() == 1);
  CHECK(both.items_of("bed")[0]->id == "b");
  CHECK(both.items_of("").empty());
  CHECK(both.items_of("piano").empty());
  CHECK(both.find("c") != nullptr);
  CHECK(both.find("zzz") == nullptr);

  CHECK_THROWS_WITH(merge(first, first), Catch::Contains("duplicate item id 'a'"));
  CHECK_THROWS_WITH(FurnitureCatalog({box_item("s", "/x.obj", {1.0f, 0.0f, 1.0f})}),
                    Catch::Contains("s: size_m = (1 0 1): every side must be > 0"));
  CHECK_THROWS_WITH(FurnitureCatalog({box_item("n", "", Vec3f::Ones())}),
                    Catch::Contains("n: neither a model nor a model_path"));
  CHECK_THROWS_WITH(FurnitureCatalog({box_item("", "/x.obj", Vec3f::Ones())}), Catch::Contains("empty id"));
}

TEST_CASE("catalog: choosing the catalog source by name", "[catalog]") {
  CHECK(parse_catalog_source("primitives") == CatalogSource::primitives);
  CHECK(parse_catalog_source("sh3d") == CatalogSource::sh3d);
  CHECK(parse_catalog_source("both") == CatalogSource::both);
  CHECK(to_string(CatalogSource::both) == "both");
  CHECK_THROWS_WITH(parse_catalog_source("all"), Catch::Contains("catalog source 'all': must be one of"));
  const FurnitureCatalog primitives =
      make_catalog(CatalogSource::primitives, "/nonexistent", CategoryRules());
  CHECK(!primitives.items().empty());
  CHECK_THROWS_WITH(make_catalog(CatalogSource::both, "/nonexistent", CategoryRules()),
                    Catch::Contains("no Sweet Home 3D catalog"));
}

}  // namespace
}  // namespace stegnav::scene
