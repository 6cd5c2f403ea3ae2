// Choosing the catalogs of a run by name.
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

FurnitureCatalog make_catalog(CatalogSource source, const std::string& assets_dir,
                              const CategoryRules& rules) {
  switch (source) {
    case CatalogSource::primitives: return make_primitive_catalog();
    case CatalogSource::sh3d: return load_sh3d_catalog(assets_dir, rules);
    case CatalogSource::both: return merge(make_primitive_catalog(), load_sh3d_catalog(assets_dir, rules));
  }
  return {};
}

}  // namespace stegnav::scene
