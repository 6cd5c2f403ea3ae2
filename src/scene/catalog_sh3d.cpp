// Reading Sweet Home 3D furniture catalogs (.properties files with keys
// name#N, model#N, width#N, ... for N = 1, 2, ... until name#N is missing).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/properties_reader.hpp"

namespace stegnav::scene {
namespace {

namespace fs = std::filesystem;

constexpr float kCentimetre = 0.01f;
const char* const kDefaultCatalog = "com/eteks/sweethome3d/io/DefaultFurnitureCatalog.properties";
const char* const kPluginCatalog = "PluginFurnitureCatalog.properties";

// The whole of `text` as a float, or false.
bool parse_float(const std::string& text, float* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  *value = std::strtof(text.c_str(), &end);
  return end == text.c_str() + text.size() && std::isfinite(*value);
}

// Reads the keys of one item (key#n) of a catalog file.
class ItemReader {
 public:
  ItemReader(const Properties& properties, int n) : properties_(properties), n_(n) {}

  std::string key(const char* name) const { return cat(name, "#", n_); }

  std::string text(const char* name, const std::string& fallback = "") const {
    return properties_.get(key(name), fallback);
  }

  std::string required(const char* name) const {
    const std::string* value = properties_.find(key(name));
    if (value == nullptr || value->empty()) {
      throw Error(cat(properties_.source(), ": item ", n_, " (", text("name"), "): missing ", key(name)));
    }
    return *value;
  }

  float number(const char* name, bool is_required, float fallback = 0.0f) const {
    const std::string value = is_required ? required(name) : text(name);
    if (value.empty()) return fallback;
    float result = 0.0f;
    if (!parse_float(value, &result)) {
      throw Error(cat(properties_.where(key(name)), ": ", key(name), " = '", value, "': expected a number"));
    }
    return result;
  }

  bool flag(const char* name) const {
    const std::string value = text(name, "false");
    if (value != "true" && value != "false") {
      throw Error(
          cat(properties_.where(key(name)), ": ", key(name), " = '", value, "': expected true or false"));
    }
    return value == "true";
  }

  // modelRotation#n: nine numbers, the rows of a 3 x 3 matrix
  Eigen::Matrix3f rotation() const {
    const std::string value = text("modelRotation");
    Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
    if (value.empty()) return rotation;
    std::istringstream in(value);
    for (int i = 0; i < 9; ++i) {
      std::string word;
      float element = 0.0f;
      if (!(in >> word) || !parse_float(word, &element)) {
        throw Error(cat(properties_.where(key("modelRotation")), ": ", key("modelRotation"), " = '", value,
                        "': expected 9 numbers"));
      }
      rotation(i / 3, i % 3) = element;
    }
    return rotation;
  }

 private:
  const Properties& properties_;
  int n_;
};

// A model path of the catalog (absolute inside the jar or .sh3f, or relative
// to it) as a file under model_root.
std::string resolve_model_path(const std::string& model_root, const std::string& model) {
  const std::string inside = model.front() == '/' ? model.substr(1) : model;
  return (fs::absolute(model_root) / inside).lexically_normal().string();
}

CatalogItem read_item(const Properties& properties, int n, const std::string& model_root,
                      const std::string& source, const std::string& license, const CategoryRules& rules) {
  const ItemReader reader(properties, n);
  CatalogItem item;
  item.name = reader.required("name");
  item.id = reader.text("id", cat(source, "#", n));
  item.catalog_category = reader.required("category");
  item.source = source;
  item.model_path = resolve_model_path(model_root, reader.required("model"));
  item.model_rotation = reader.rotation();
  item.size_m = kCentimetre * Vec3f(reader.number("width", true), reader.number("height", true),
                                    reader.number("depth", true));
  if (!(item.size_m.array() > 0.0f).all()) {
    throw Error(cat(properties.where(reader.key("width")), ": item ", n, " (", item.name,
                    "): width, height and depth must be > 0"));
  }
  item.elevation_m = kCentimetre * reader.number("elevation", false);
  item.door_or_window = reader.flag("doorOrWindow");
  item.creator = reader.text("creator");
  item.license = reader.text("license", license);
  // doors and windows are kept for the walls, never as benchmark objects
  item.category = item.door_or_window ? "" : rules.category_of(item.name, item.catalog_category);
  return item;
}

// The catalog folders of a fetch-assets.sh layout: (properties, model root, source).
struct CatalogFile {
  std::string properties;
  std::string model_root;
  std::string source;
};

std::vector<CatalogFile> find_catalog_files(const fs::path& sh3d) {
  std::vector<CatalogFile> files;
  const fs::path default_root = sh3d / "default";
  if (fs::is_regular_file(default_root / kDefaultCatalog)) {
    files.push_back({(default_root / kDefaultCatalog).string(), default_root.string(), "sh3d-default"});
  }
  std::vector<fs::path> libraries;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(sh3d / "furniture", ec)) {
    if (fs::is_regular_file(entry.path() / kPluginCatalog)) libraries.push_back(entry.path());
  }
  std::sort(libraries.begin(), libraries.end());
  for (const fs::path& library : libraries) {
    files.push_back({(library / kPluginCatalog).string(), library.string(),
                     "sh3d-" + ascii_lower(library.filename().string())});
  }
  return files;
}

}  // namespace

FurnitureCatalog read_sh3d_catalog_file(const std::string& properties_path, const std::string& model_root,
                                        const std::string& source, const CategoryRules& rules) {
  const Properties properties = Properties::read_file(properties_path);
  const std::string license = properties.get("license", "unknown");
  std::vector<CatalogItem> items;
  for (int n = 1; properties.find(cat("name#", n)) != nullptr; ++n) {
    items.push_back(read_item(properties, n, model_root, source, license, rules));
  }
  return FurnitureCatalog(std::move(items));
}

FurnitureCatalog load_sh3d_catalog(const std::string& assets_dir, const CategoryRules& rules) {
  const fs::path sh3d = fs::path(assets_dir) / "sh3d";
  const std::vector<CatalogFile> files = find_catalog_files(sh3d);
  if (files.empty()) {
    throw Error(cat(assets_dir, ": no Sweet Home 3D catalog under ", sh3d.string(),
                    " (run scripts/fetch-assets.sh)"));
  }
  FurnitureCatalog catalog;
  for (const CatalogFile& file : files) {
    catalog = merge(catalog, read_sh3d_catalog_file(file.properties, file.model_root, file.source, rules));
  }
  return catalog;
}

}  // namespace stegnav::scene
