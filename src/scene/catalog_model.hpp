#pragma once
// Bringing a model file's mesh into its catalog item's frame.
#include "stegnav/core/mesh.hpp"
#include "stegnav/scene/catalog.hpp"

namespace stegnav::scene {

// Rotates every point by `rotation` (p' = R p; a mirroring R also flips the
// winding so faces stay front-facing), then translates and scales each axis
// so that the bounds become [-size/2, size/2] in x and z and [0, size.y] in
// y. Throws stegnav::Error (prefixed by `what`) for a mesh that is flat
// along an axis whose size is asked for.
void fit_to_size(const Eigen::Matrix3f& rotation, const Vec3f& size_m, const std::string& what,
                 TriangleMesh* mesh);

// Loads item.model_path with textures (sim::load_mesh) and fits it to the
// item's frame. Throws stegnav::Error naming the model file.
TriangleMesh load_item_model(const CatalogItem& item);

}  // namespace stegnav::scene
