// Writes the synthetic render-benchmark scene: an 8 m room holding a 4 x 4
// grid of finely tessellated spheres, at least N triangles (default 300k), in
// HM3D's layout with one instance per sphere.
//   write_bench_scene OUT_DIR [MIN_TRIANGLES]
#include <cstdio>
#include <cstdlib>
#include <string>

#include "stegnav/core/error.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: write_bench_scene OUT_DIR [MIN_TRIANGLES]\n");
    return 2;
  }
  const size_t min_triangles = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : 300000;
  try {
    using namespace stegnav;
    const TriangleMesh mesh = test::make_tessellated_scene(min_triangles);
    // one instance per material: the room's three, then the spheres'
    std::vector<std::string> categories;
    std::vector<std::uint32_t> instance_of_material;
    for (size_t m = 0; m < mesh.materials.size(); ++m) {
      categories.push_back(m < 3 ? mesh.materials[m].name : "ball");
      instance_of_material.push_back(static_cast<std::uint32_t>(m + 1));
    }
    const std::string path = test::write_hm3d_scene(argv[1], "bench", mesh,
                                                    test::instances_by_material(mesh, instance_of_material),
                                                    test::make_annotations(categories));
    std::printf("%s: %zu triangles\n", path.c_str(), mesh.triangle_count());
  } catch (const stegnav::Error& e) {
    std::fprintf(stderr, "write_bench_scene: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
