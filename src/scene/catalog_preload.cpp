// Loading every mapped model up front, dropping the ones that fail.
#include <chrono>

#include "stegnav/core/log.hpp"
#include "stegnav/scene/catalog.hpp"
#include "stegnav/scene/color_names.hpp"

namespace stegnav::scene {

FurnitureCatalog preload_models(const FurnitureCatalog& catalog, ModelLoadReport* report) {
  ModelLoadReport local;
  ModelLoadReport& out = report != nullptr ? *report : local;
  out = ModelLoadReport{};
  const auto start = std::chrono::steady_clock::now();
  std::vector<CatalogItem> items;
  std::vector<std::shared_ptr<FurnitureCatalog::ModelSlot>> slots;
  for (size_t i = 0; i < catalog.items_.size(); ++i) {
    CatalogItem item = catalog.items_[i];
    // unmapped items are kept without loading; a mapped one must load
    if (!item.category.empty()) {
      try {
        const TriangleMesh& mesh = catalog.model(catalog.items_[i]);
        if (item.color_name.empty()) item.color_name = dominant_color_name(mesh);
        ++out.loaded;
      } catch (const Error& e) {
        log_warn("catalog: skipping ", item.id, ": ", e.what());
        out.failed.push_back(cat(item.id, ": ", e.what()));
        continue;
      }
    }
    items.push_back(std::move(item));
    slots.push_back(catalog.slots_[i]);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return FurnitureCatalog::from_slots(std::move(items), std::move(slots));
}

}  // namespace stegnav::scene
