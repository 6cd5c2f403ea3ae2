// A scene's navmesh: the habitat-sim file beside its mesh, or baked.
#include <chrono>
#include <filesystem>

#include "stegnav/core/elapsed.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/strings.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {

std::optional<std::string> navmesh_file_beside(const std::string& mesh_path) {
  namespace fs = std::filesystem;
  const fs::path path(mesh_path);
  std::string name = path.stem().string();
  if (ends_with(name, ".basis")) name.resize(name.size() - 6);
  for (const char* tail : {".navmesh", ".basis.navmesh"}) {
    const fs::path candidate = path.parent_path() / (name + tail);
    std::error_code error;
    if (fs::is_regular_file(candidate, error)) return candidate.string();
  }
  return std::nullopt;
}

SceneNavMesh navmesh_for_scene(const TriangleMesh& mesh, const std::string& mesh_path, const std::string& name,
                               const NavMeshSettings& settings, NavMeshSource source) {
  SceneNavMesh out;
  const auto start = std::chrono::steady_clock::now();
  const std::optional<std::string> file =
      source == NavMeshSource::automatic ? navmesh_file_beside(mesh_path) : std::nullopt;
  if (file) {
    out.navmesh = NavMesh::load(*file);
    out.file = *file;
    const Box3f a = out.navmesh->bounds_m(), b = mesh.bounds();
    const bool overlap = a.min_m.x() <= b.max_m.x() && b.min_m.x() <= a.max_m.x() && a.min_m.z() <= b.max_m.z() &&
                         b.min_m.z() <= a.max_m.z();
    if (!overlap) {
      throw Error(cat(*file, ": the navmesh (x ", a.min_m.x(), "..", a.max_m.x(), ", z ", a.min_m.z(), "..",
                      a.max_m.z(), ") does not overlap the scene's mesh (x ", b.min_m.x(), "..", b.max_m.x(), ", z ",
                      b.min_m.z(), "..", b.max_m.z(), "); is the mesh z-up? bake instead with --bake"));
    }
  } else {
    out.navmesh = NavMesh::bake(mesh, settings, name);
  }
  out.seconds = seconds_since(start);
  return out;
}

}  // namespace stegnav::sim
