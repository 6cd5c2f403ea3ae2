// Choosing the catalogs of a run by name.
#include <algorithm>

#include "stegnav/core/error.hpp"
#include "stegnav/scene/catalog.hpp"

namespace stegnav::scene {

CatalogSource parse_catalog_source(std::string_view name) {
  if (name == "primitives") return CatalogSource::primitives;
  if (name == "sh3d") return CatalogSource::sh3d;
  if (name == "both") return CatalogSource::both;
  throw Error(cat("catalog source '", name, "': must be one of primitives, sh3d, both"));
}

std::string_view to_string(CatalogSource source) {
  switch (source) {
    case CatalogSource::primitives: return "primitives";
    case CatalogSource::sh3d: return "sh3d";
    case CatalogSource::both: return "both";
  }
  return "?";
}

FurnitureCatalog with_primitive_fallbacks(const FurnitureCatalog& catalog) {
  const std::vector<std::string> present = catalog.categories();
  std::vector<CatalogItem> items;
  std::vector<TriangleMesh> models;
  const FurnitureCatalog primitives = make_primitive_catalog();
  for (const CatalogItem& item : primitives.items()) {
    if (std::binary_search(present.begin(), present.end(), item.category)) continue;
    items.push_back(item);
    items.back().primitive_fallback = true;
    models.push_back(primitives.model(item));
  }
  return merge(catalog, FurnitureCatalog(std::move(items), std::move(models)));
}

FurnitureCatalog make_catalog(CatalogSource source, const std::string& assets_dir,
                              const CategoryRules& rules) {
  switch (source) {
    case CatalogSource::primitives: return make_primitive_catalog();
    case CatalogSource::sh3d: return with_primitive_fallbacks(load_sh3d_catalog(assets_dir, rules));
    case CatalogSource::both: return merge(make_primitive_catalog(), load_sh3d_catalog(assets_dir, rules));
  }
  return {};
}

}  // namespace stegnav::scene
