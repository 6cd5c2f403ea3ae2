// The built-in primitive catalog: every variant of every kind, built.
#include <algorithm>

#include "primitive_builder.hpp"
#include "stegnav/scene/catalog.hpp"

namespace stegnav::scene {
namespace {

// All kinds, grouped as their files are.
std::vector<PrimitiveKind> all_kinds() {
  std::vector<PrimitiveKind> kinds;
  for (auto group : {seating_kinds, bedroom_kinds, kitchen_kinds, table_kinds, bathroom_kinds, living_kinds,
                     decor_kinds, tabletop_kinds, household_kinds, appliance_kinds, fixture_kinds}) {
    for (PrimitiveKind& kind : group()) kinds.push_back(std::move(kind));
  }
  return kinds;
}

// "coffee table" -> "coffee_table": ids keep to one word.
std::string id_word(std::string category) {
  std::replace(category.begin(), category.end(), ' ', '_');
  return category;
}

CatalogItem item_of(const PrimitiveKind& kind, const PrimitiveVariant& variant) {
  CatalogItem item;
  item.id = cat("primitives#", id_word(kind.category), "_", variant.suffix);
  item.name = variant.name;
  item.catalog_category = kind.catalog_category;
  item.category = kind.category;
  item.color_name = variant.color_name;
  item.source = "primitives";
  item.size_m = variant.size_m;
  item.elevation_m = variant.elevation_m;
  item.seat_height_m = variant.seat_height_m;
  item.shelf_heights_m = variant.shelf_heights_m;
  item.creator = "stegnav";
  item.license = "same as stegnav (generated in code)";
  return item;
}

}  // namespace

FurnitureCatalog make_primitive_catalog() {
  std::vector<CatalogItem> items;
  std::vector<TriangleMesh> models;
  for (const PrimitiveKind& kind : all_kinds()) {
    for (const PrimitiveVariant& variant : kind.variants) {
      PartBuilder builder(variant);
      kind.build(&builder);
      items.push_back(item_of(kind, variant));
      models.push_back(builder.take());
    }
  }
  return FurnitureCatalog(std::move(items), std::move(models));
}

}  // namespace stegnav::scene
