#include "catalog_model.hpp"

#include <utility>

#include "stegnav/core/error.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::scene {

void fit_to_size(const Eigen::Matrix3f& rotation, const Vec3f& size_m, const std::string& what,
                 TriangleMesh* mesh) {
  for (Vec3f& p : mesh->positions_m) p = rotation * p;
  // a mirror turns counter-clockwise faces clockwise: swap two corners back
  if (rotation.determinant() < 0.0f) {
    for (size_t t = 0; t < mesh->triangle_count(); ++t)
      std::swap(mesh->indices[3 * t + 1], mesh->indices[3 * t + 2]);
  }
  const Box3f bounds = mesh->bounds();
  const Vec3f extent = bounds.size_m();
  for (int axis = 0; axis < 3; ++axis) {
    if (!(extent[axis] > 1e-9f)) {
      throw Error(cat(what, ": model is flat along ", "xyz"[axis], " (extent ", extent[axis],
                      "), cannot scale it to ", size_m[axis], " m"));
    }
  }
  // base centre of the bounds to the origin, then each axis to its size
  const Vec3f base(bounds.center_m().x(), bounds.min_m.y(), bounds.center_m().z());
  const Vec3f scale = size_m.cwiseQuotient(extent);
  for (Vec3f& p : mesh->positions_m) p = (p - base).cwiseProduct(scale);
}

TriangleMesh load_item_model(const CatalogItem& item) {
  if (item.model_path.empty()) throw Error(cat(item.id, ": item has no model file"));
  TriangleMesh mesh = sim::load_mesh(item.model_path, /*load_textures=*/true);
  fit_to_size(item.model_rotation, item.size_m, item.model_path, &mesh);
  mesh.validate(item.model_path);
  return mesh;
}

}  // namespace stegnav::scene
