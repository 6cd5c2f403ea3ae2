#include "stegnav/scene/catalog.hpp"

#include <algorithm>
#include <mutex>
#include <set>

#include "catalog_model.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::scene {

// One item's model, loaded at most once; a failure is kept as its message.
struct FurnitureCatalog::ModelSlot {
  std::once_flag once;
  TriangleMesh mesh;
  std::string error;  // non-empty when loading failed
};

namespace {

void check_item(const CatalogItem& item, bool has_model) {
  if (item.id.empty()) throw Error(cat("catalog item '", item.name, "': empty id"));
  if (!(item.size_m.array() > 0.0f).all() || !item.size_m.allFinite()) {
    throw Error(cat(item.id, ": size_m = (", item.size_m.transpose(), "): every side must be > 0"));
  }
  if (!has_model && item.model_path.empty()) throw Error(cat(item.id, ": neither a model nor a model_path"));
}

}  // namespace

FurnitureCatalog::FurnitureCatalog(std::vector<CatalogItem> items, std::vector<TriangleMesh> models) {
  if (!models.empty() && models.size() != items.size()) {
    throw Error(cat("catalog: ", models.size(), " models for ", items.size(), " items"));
  }
  std::vector<std::shared_ptr<ModelSlot>> slots;
  for (size_t i = 0; i < items.size(); ++i) {
    auto slot = std::make_shared<ModelSlot>();
    const bool built = !models.empty() && models[i].triangle_count() > 0;
    check_item(items[i], built);
    if (built) std::call_once(slot->once, [&] { slot->mesh = std::move(models[i]); });
    slots.push_back(std::move(slot));
  }
  *this = from_slots(std::move(items), std::move(slots));
}

FurnitureCatalog FurnitureCatalog::from_slots(std::vector<CatalogItem> items,
                                              std::vector<std::shared_ptr<ModelSlot>> slots) {
  STEGNAV_CHECK(items.size() == slots.size(), "one model slot per item");
  FurnitureCatalog catalog;
  catalog.items_ = std::move(items);
  catalog.slots_ = std::move(slots);
  for (size_t i = 0; i < catalog.items_.size(); ++i) {
    const CatalogItem& item = catalog.items_[i];
    if (!catalog.index_.emplace(item.id, i).second) {
      throw Error(cat("catalog: duplicate item id '", item.id, "' (", item.source, ")"));
    }
  }
  return catalog;
}

std::vector<const CatalogItem*> FurnitureCatalog::items_of(const std::string& category) const {
  std::vector<const CatalogItem*> out;
  if (category.empty()) return out;
  for (const CatalogItem& item : items_) {
    if (item.category == category) out.push_back(&item);
  }
  return out;
}

std::vector<std::string> FurnitureCatalog::categories() const {
  std::set<std::string> names;
  for (const CatalogItem& item : items_) {
    if (!item.category.empty()) names.insert(item.category);
  }
  return {names.begin(), names.end()};
}

const CatalogItem* FurnitureCatalog::find(const std::string& id) const {
  auto it = index_.find(id);
  return it == index_.end() ? nullptr : &items_[it->second];
}

size_t FurnitureCatalog::index_of(const CatalogItem& item) const {
  // an item of this catalog by address, else by id (a copy of one)
  if (!items_.empty() && &item >= items_.data() && &item < items_.data() + items_.size()) {
    return static_cast<size_t>(&item - items_.data());
  }
  auto it = index_.find(item.id);
  STEGNAV_CHECK(it != index_.end(), cat("item '", item.id, "' is not in this catalog"));
  return it->second;
}

const TriangleMesh& FurnitureCatalog::model(const CatalogItem& item) const {
  const size_t i = index_of(item);
  ModelSlot& slot = *slots_[i];
  std::call_once(slot.once, [&] {
    try {
      slot.mesh = load_item_model(items_[i]);
    } catch (const Error& e) {
      slot.error = e.what();
    }
  });
  if (!slot.error.empty()) throw Error(slot.error);
  return slot.mesh;
}

FurnitureCatalog merge(const FurnitureCatalog& a, const FurnitureCatalog& b) {
  std::vector<CatalogItem> items = a.items_;
  items.insert(items.end(), b.items_.begin(), b.items_.end());
  std::vector<std::shared_ptr<FurnitureCatalog::ModelSlot>> slots = a.slots_;
  slots.insert(slots.end(), b.slots_.begin(), b.slots_.end());
  return FurnitureCatalog::from_slots(std::move(items), std::move(slots));
}

}  // namespace stegnav::scene
