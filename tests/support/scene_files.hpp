#pragma once
// Writing scenes in HM3D's file layout, as the scene loader reads them:
//   <dir>/<name>.glb           the render mesh
//   <dir>/<name>.semantic.glb  the same triangles, each painted (COLOR_0 on its
//                              three unshared vertices) with its instance's colour
//   <dir>/<name>.semantic.txt  the annotations: id, colour, category, region
// The loader recovers each render triangle's instance from the semantic
// triangle at the same place, via its colour looked up in semantic.txt.
#include <cstdint>
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"
#include "stegnav/scene/catalog.hpp"
#include "stegnav/sim/semantic_txt.hpp"

namespace stegnav::test {

// The built-in primitive furniture catalog, made once.
const scene::FurnitureCatalog& primitive_catalog();

// The semantic mesh of write_hm3d_scene: the render mesh's triangles in the
// same order with the same materials (textures dropped), every triangle with
// three vertices of its own coloured with its instance's annotation colour
// (instance 0: black). Throws stegnav::Error when triangle_instance does not
// have one id per triangle, names an id missing from the annotations, or an
// annotation uses black (reserved for instance 0).
TriangleMesh make_semantic_mesh(const TriangleMesh& render_mesh,
                                const std::vector<std::uint32_t>& triangle_instance,
                                const sim::SemanticAnnotations& annotations);

// Writes the three files (creating `dir` when missing) and returns the path
// of the render mesh, <dir>/<name>.glb.
std::string write_hm3d_scene(const std::string& dir, const std::string& name,
                             const TriangleMesh& render_mesh,
                             const std::vector<std::uint32_t>& triangle_instance,
                             const sim::SemanticAnnotations& annotations);

// Annotations for ids 1..n with the given categories, region -1, and distinct
// deterministic colours (never black).
sim::SemanticAnnotations make_annotations(const std::vector<std::string>& categories);

// The instance of each triangle when every material is one instance:
// instance_of_material[triangle_material[t]] (0 for materials past its end).
std::vector<std::uint32_t> instances_by_material(const TriangleMesh& mesh,
                                                 const std::vector<std::uint32_t>& instance_of_material);

}  // namespace stegnav::test
