// Sweet Home 3D catalogs: a small library the test writes, and the real
// catalogs when scripts/fetch-assets.sh has fetched them.
#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/catalog.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/eval_runs.hpp"

namespace stegnav::scene {
namespace {

using test::write_text;

namespace fs = std::filesystem;

// A unit cube OBJ (no MTL: one default material) from (0, 0, 0) to `hi`.
void write_cube_obj(const std::string& path, const Vec3f& hi) {
  std::ostringstream obj;
  for (int k = 0; k < 8; ++k) {
    const bool x1 = k % 4 == 1 || k % 4 == 2, y1 = k % 4 >= 2, z1 = k >= 4;
    obj << "v " << (x1 ? hi.x() : 0) << " " << (y1 ? hi.y() : 0) << " " << (z1 ? hi.z() : 0) << "\n";
  }
  obj << "f 1 4 3 2\nf 5 6 7 8\nf 1 5 8 4\nf 2 3 7 6\nf 1 2 6 5\nf 4 8 7 3\n";
  write_text(path, obj.str());
}

const char* const kLibrary =
    "# PluginFurnitureCatalog.properties\n"
    "id=Test#Library\n"
    "name=Test catalog\n"
    "license=Creative Commons Attribution 4.0 \\u00a9 Tester\n"
    "\n"
    "id#1=Test#bed\n"
    "name#1=Test bed\n"
    "category#1=Bedroom\n"
    "model#1=/testlib/bed/bed.obj\n"
    "width#1=160\n"
    "depth#1=200\n"
    "height#1=\\\n"
    "    50\n"
    "elevation#1=10\n"
    "doorOrWindow#1=false\n"
    "creator#1=Some One\n"
    "modelRotation#1=1 0 0 0 0 1 0 -1 0\n"
    "\n"
    "name#2=Window\n"
    "category#2=Doors and windows\n"
    "model#2=testlib/window.obj\n"
    "width#2=100\n"
    "depth#2=20\n"
    "height#2=120\n"
    "doorOrWindow#2=true\n"
    "\n"
    "id#3=Test#chair\n"
    "name#3=Broken chair\n"
    "category#3=Living room\n"
    "model#3=/testlib/none/none.obj\n"
    "width#3=40\n"
    "depth#3=40\n"
    "height#3=90\n";

CategoryRules test_rules() {
  return CategoryRules(
      {{"bed", {"bed"}, {}, {}}, {"chair", {"chair"}, {}, {}}, {"window", {"window"}, {}, {}}});
}

TEST_CASE("sh3d catalog: a library laid out as fetch-assets.sh does", "[catalog]") {
  test::TempDir assets;
  const std::string library = assets.path("sh3d/furniture/TestLib");
  write_text(library + "/PluginFurnitureCatalog.properties", kLibrary);
  write_cube_obj(library + "/testlib/bed/bed.obj", {1.6f, 2.0f, 0.5f});  // z-up: height along z
  write_cube_obj(library + "/testlib/window.obj", {1.0f, 1.0f, 0.2f});
  const FurnitureCatalog catalog = load_sh3d_catalog(assets.root(), test_rules());
  REQUIRE(catalog.items().size() == 3);

  const CatalogItem& bed = catalog.items()[0];
  CHECK(bed.id == "Test#bed");
  CHECK(bed.name == "Test bed");
  CHECK(bed.catalog_category == "Bedroom");
  CHECK(bed.category == "bed");
  CHECK(bed.source == "sh3d-testlib");
  CHECK(bed.model_path == fs::path(library + "/testlib/bed/bed.obj").lexically_normal().string());
  CHECK(bed.size_m.isApprox(Vec3f(1.6f, 0.5f, 2.0f)));
  CHECK(bed.elevation_m == Approx(0.1f));
  CHECK(bed.creator == "Some One");
  CHECK(bed.license == "Creative Commons Attribution 4.0 \xC2\xA9 Tester");
  CHECK_FALSE(bed.door_or_window);
  CHECK(bed.color_name.empty());  // known once the model is loaded

  const CatalogItem& window = catalog.items()[1];
  CHECK(window.id == "sh3d-testlib#2");  // no id#2: made from the source and number
  CHECK(window.door_or_window);
  CHECK(window.category == "");  // doors and windows are never benchmark objects
  CHECK(catalog.items()[2].category == "chair");

  // the bed's model: rotated from z-up, then sized
  const TriangleMesh& mesh = catalog.model(bed);
  CHECK(mesh.bounds().size_m().isApprox(bed.size_m, 1e-5f));

  // loading all mapped models drops the broken chair, keeps the unmapped window
  ModelLoadReport report;
  const FurnitureCatalog loaded = preload_models(catalog, &report);
  CHECK(report.loaded == 1);
  REQUIRE(report.failed.size() == 1);
  CHECK_THAT(report.failed[0], Catch::StartsWith("Test#chair: ") && Catch::Contains("none.obj"));
  REQUIRE(loaded.items().size() == 2);
  CHECK(loaded.find("Test#chair") == nullptr);
  CHECK(loaded.find("sh3d-testlib#2") != nullptr);
  CHECK(loaded.items()[0].color_name == "grey");  // assimp's default material, 0.6 grey
  CHECK(&loaded.model(loaded.items()[0]) == &mesh);  // the cache is shared
}

TEST_CASE("sh3d catalog: malformed entries are errors naming file and line", "[catalog]") {
  test::TempDir dir;
  const std::string path = dir.path("PluginFurnitureCatalog.properties");
  auto read = [&](const std::string& text) {
    write_text(path, text);
    return read_sh3d_catalog_file(path, dir.root(), "sh3d-test", test_rules());
  };
  const std::string item = "name#1=Chair\ncategory#1=Office\nmodel#1=/c.obj\nwidth#1=40\ndepth#1=40\n";
  CHECK(read(item + "height#1=90\n").items().size() == 1);
  CHECK_THROWS_WITH(read(item + "height#1=tall\n"),
                    Catch::Contains(path + ":6: height#1 = 'tall': expected a number"));
  CHECK_THROWS_WITH(read(item), Catch::Contains(path + ": item 1 (Chair): missing height#1"));
  CHECK_THROWS_WITH(read(item + "height#1=0\n"), Catch::Contains("width, height and depth must be > 0"));
  CHECK_THROWS_WITH(read(item + "height#1=90\ndoorOrWindow#1=yes\n"),
                    Catch::Contains(path + ":7: doorOrWindow#1 = 'yes': expected true or false"));
  CHECK_THROWS_WITH(read(item + "height#1=90\nmodelRotation#1=1 0 0 0 1 0\n"),
                    Catch::Contains(path + ":7: modelRotation#1 = '1 0 0 0 1 0': expected 9 numbers"));
  CHECK_THROWS_WITH(load_sh3d_catalog(dir.root(), test_rules()), Catch::Contains("no Sweet Home 3D catalog"));
}

// The real catalogs, when fetched: counts, mapped categories, and a few models.
TEST_CASE("sh3d catalog: the real Sweet Home 3D catalogs (when fetched)", "[catalog][assets]") {
  const std::string assets = test::source_dir() + "/assets";
  if (!fs::is_directory(assets + "/sh3d")) {
    WARN("SKIPPED: no Sweet Home 3D assets in " << assets << "/sh3d (run scripts/fetch-assets.sh)");
    return;
  }
  const CategoryRules rules =
      CategoryRules::read_file(test::source_dir() + "/configs/catalog_categories.json");
  const FurnitureCatalog catalog = load_sh3d_catalog(assets, rules);
  std::map<std::string, int> per_source, mapped_per_source;
  for (const CatalogItem& item : catalog.items()) {
    ++per_source[item.source];
    if (!item.category.empty()) ++mapped_per_source[item.source];
  }
  std::ostringstream counts;
  for (const auto& [source, count] : per_source)
    counts << source << ": " << count << " items, " << mapped_per_source[source] << " mapped\n";
  std::ostringstream categories;
  for (const std::string& category : catalog.categories())
    categories << category << " " << catalog.items_of(category).size() << ", ";
  WARN("sh3d catalog: " << catalog.items().size() << " items\n"
                        << counts.str() << "mapped: " << categories.str());
  CHECK(per_source.size() >= 6);
  for (const char* objectnav : {"chair", "sofa", "bed", "toilet", "tv", "plant"}) {
    INFO(objectnav);
    CHECK(catalog.items_of(objectnav).size() >= 2);
  }
  // the first two models of every category load, sized
  const auto start = std::chrono::steady_clock::now();
  int loaded = 0;
  for (const std::string& category : catalog.categories()) {
    const auto items = catalog.items_of(category);
    for (size_t i = 0; i < std::min<size_t>(2, items.size()); ++i) {
      INFO(items[i]->id << " " << items[i]->model_path);
      const TriangleMesh& mesh = catalog.model(*items[i]);
      CHECK((mesh.bounds().size_m() - items[i]->size_m).cwiseAbs().maxCoeff() < 1e-3f);
      ++loaded;
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  WARN("sh3d catalog: loaded " << loaded << " models in " << seconds << " s");
}

// Hidden (run with "[.measure]"): loads every mapped model of the real
// catalogs and reports failures and time, for docs/catalogs.md.
TEST_CASE("sh3d catalog: measure loading every mapped model", "[.measure]") {
  const std::string assets = test::source_dir() + "/assets";
  if (!fs::is_directory(assets + "/sh3d")) {
    WARN("SKIPPED: no Sweet Home 3D assets in " << assets << "/sh3d (run scripts/fetch-assets.sh)");
    return;
  }
  const CategoryRules rules =
      CategoryRules::read_file(test::source_dir() + "/configs/catalog_categories.json");
  ModelLoadReport report;
  const FurnitureCatalog loaded = preload_models(load_sh3d_catalog(assets, rules), &report);
  std::ostringstream failed;
  for (const std::string& failure : report.failed) failed << "  " << failure << "\n";
  std::map<std::string, std::map<std::string, int>> colors;
  for (const CatalogItem& item : loaded.items()) {
    if (!item.category.empty()) ++colors[item.category][item.color_name];
  }
  std::ostringstream by_category;
  for (const auto& [category, names] : colors) {
    by_category << category << ":";
    for (const auto& [name, count] : names) by_category << " " << name << " " << count;
    by_category << "\n";
  }
  WARN("loaded " << report.loaded << " mapped models in " << report.seconds << " s; " << report.failed.size()
                 << " failed:\n" << failed.str() << "colours:\n" << by_category.str());

  // every model, mapped or not, and a markdown table of mapped items per category and source
  const FurnitureCatalog all = merge(make_primitive_catalog(), load_sh3d_catalog(assets, rules));
  int unloadable = 0;
  std::map<std::string, std::map<std::string, int>> table;
  std::set<std::string> sources;
  for (const CatalogItem& item : all.items()) {
    sources.insert(item.source);
    try {
      all.model(item);
    } catch (const Error& e) {
      ++unloadable;
      WARN(e.what());
    }
    if (!item.category.empty()) ++table[item.category][item.source];
  }
  std::ostringstream markdown;
  markdown << "| category |";
  for (const std::string& source : sources) markdown << " " << source << " |";
  markdown << "\n";
  for (const auto& [category, counts] : table) {
    markdown << "| " << category << " |";
    for (const std::string& source : sources) {
      auto it = counts.find(source);
      markdown << " " << (it == counts.end() ? 0 : it->second) << " |";
    }
    markdown << "\n";
  }
  WARN(all.items().size() << " items, " << unloadable << " models unloadable\n" << markdown.str());
}

}  // namespace
}  // namespace stegnav::scene
