#pragma once
// The furniture catalogs the house generator draws from: built-in primitive
// furniture (no download needed) and the Sweet Home 3D catalogs that
// scripts/fetch-assets.sh extracts into assets/sh3d/. See docs/catalogs.md.
//
// Every model is given in the item's own frame: y up, base on y = 0, centred
// on x = z = 0, front facing +z, and exactly size_m across.
#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/scene/category_rules.hpp"

namespace stegnav::scene {

struct CatalogItem {
  std::string id;                // unique in a catalog: "primitives#chair_wood_brown", "eTeks#bed140x190"
  std::string name;              // the source's display name, e.g. "Bed 140x190"
  std::string catalog_category;  // the source's category, e.g. "Bedroom"
  // benchmark category: HM3D-Semantics' raw name, lower case, words separated
  // by spaces ("bed", "coffee table"); "" = unmapped (not placed as an object)
  std::string category;
  std::string color_name;        // dominant colour (color_palette()); "" until the model is loaded
  std::string source;            // "primitives", "sh3d-default", "sh3d-<library>" (lower case)
  std::string model_path;        // absolute path of the OBJ file; "" for built-in models
  // applied to the model file's points (p' = R p) before centring and sizing
  Eigen::Matrix3f model_rotation = Eigen::Matrix3f::Identity();
  Vec3f size_m = Vec3f::Ones();  // width along x, height along y, depth along z (in metres)
  float elevation_m = 0.0f;      // height of the base above the floor (in metres), e.g. a wall picture's
  float seat_height_m = 0.0f;    // seat or mattress top above the base (in metres) where pillows lie; 0 = unknown
  std::vector<float> shelf_heights_m;  // tops of the inner shelves above the base (in metres), lowest first; the top of the box is not listed
  // a built-in primitive standing in for a category the configured catalog
  // lacks (with_primitive_fallbacks); furnish() counts the objects placed from these
  bool primitive_fallback = false;
  bool door_or_window = false;   // a door or window: kept, never a benchmark object
  std::string creator;           // the model's author
  std::string license;           // the licence the source gives for it
};

// What preload_models() did.
struct ModelLoadReport {
  size_t loaded = 0;                // models that loaded (or were built in)
  std::vector<std::string> failed;  // "<id>: <error naming the model file>", one per failure
  double seconds = 0.0;             // wall time of the loading
};

class FurnitureCatalog {
 public:
  FurnitureCatalog() = default;
  // `models` is empty or has one mesh per item: a non-empty mesh is that
  // item's model, already in its frame; an empty one is loaded from
  // model_path when first asked for. Throws stegnav::Error for a duplicate or
  // empty id, a size that is not positive, or an item with neither a model
  // nor a model_path.
  explicit FurnitureCatalog(std::vector<CatalogItem> items, std::vector<TriangleMesh> models = {});

  const std::vector<CatalogItem>& items() const { return items_; }
  // Items of a benchmark category, in catalog order (empty for an unknown one).
  std::vector<const CatalogItem*> items_of(const std::string& category) const;
  // The benchmark categories present, sorted, without "".
  std::vector<std::string> categories() const;
  // The item with this id, or nullptr.
  const CatalogItem* find(const std::string& id) const;

  // The item's mesh in its own frame (see the top of this file): the model
  // file loaded with its materials and textures, model_rotation applied,
  // then scaled non-uniformly to size_m as Sweet Home 3D does. Loaded once
  // and cached; safe to call from several threads. Throws stegnav::Error
  // naming the model file when it cannot be loaded (every call, the failure
  // is cached too). `item` must belong to this catalog (by id).
  const TriangleMesh& model(const CatalogItem& item) const;

 private:
  struct ModelSlot;
  friend FurnitureCatalog merge(const FurnitureCatalog& a, const FurnitureCatalog& b);
  friend FurnitureCatalog preload_models(const FurnitureCatalog& catalog, ModelLoadReport* report);
  static FurnitureCatalog from_slots(std::vector<CatalogItem> items,
                                     std::vector<std::shared_ptr<ModelSlot>> slots);
  size_t index_of(const CatalogItem& item) const;

  std::vector<CatalogItem> items_;
  std::vector<std::shared_ptr<ModelSlot>> slots_;  // one per item, shared by catalogs built from this one
  std::unordered_map<std::string, size_t> index_;  // id -> item index
};

// The built-in furniture: composed boxes, cylinders and ellipsoids, several
// variants per category, each with named part materials and a color_name.
FurnitureCatalog make_primitive_catalog();

// The Sweet Home 3D catalogs under assets_dir (the folder fetch-assets.sh
// fills, e.g. <repo>/assets): sh3d/default/ and every sh3d/furniture/<library>/.
// Items get their benchmark category from `rules`; models are not loaded
// yet. Throws stegnav::Error naming the file and line of a malformed catalog,
// or naming assets_dir when it holds no catalog.
FurnitureCatalog load_sh3d_catalog(const std::string& assets_dir, const CategoryRules& rules);

// One catalog file: a DefaultFurnitureCatalog.properties or
// PluginFurnitureCatalog.properties whose model paths are relative to
// model_root (the folder the jar or .sh3f was unzipped into).
FurnitureCatalog read_sh3d_catalog_file(const std::string& properties_path, const std::string& model_root,
                                        const std::string& source, const CategoryRules& rules);

// The catalog with, appended, the built-in primitive items of every category
// it lacks, each marked primitive_fallback: a Sweet Home 3D catalog without
// pillows still gets pillows, and HouseLayout::primitive_fallbacks counts them.
FurnitureCatalog with_primitive_fallbacks(const FurnitureCatalog& catalog);

// Both catalogs' items, a's first; throws stegnav::Error for an id in both.
FurnitureCatalog merge(const FurnitureCatalog& a, const FurnitureCatalog& b);

// Loads the model of every mapped item (category not "") and returns the
// catalog without the mapped items whose model failed (each logged as a
// warning naming the model) and with color_name estimated from the model
// where it was "". Unmapped items are kept, unloaded.
FurnitureCatalog preload_models(const FurnitureCatalog& catalog, ModelLoadReport* report = nullptr);

// Which catalogs a run uses: "primitives", "sh3d" or "both".
enum class CatalogSource { primitives, sh3d, both };
// Throws stegnav::Error naming the value for anything else.
CatalogSource parse_catalog_source(std::string_view name);
std::string_view to_string(CatalogSource source);
// The chosen catalogs, merged (primitives first); the sh3d ones read with
// load_sh3d_catalog(assets_dir, rules). "sh3d" alone gets primitive items for
// the categories it lacks (with_primitive_fallbacks). Models are not loaded.
FurnitureCatalog make_catalog(CatalogSource source, const std::string& assets_dir,
                              const CategoryRules& rules);

}  // namespace stegnav::scene
