// A scene's navmesh: the habitat-sim file beside its mesh, or baked.
#include <chrono>
#include <cmath>
#include <filesystem>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/elapsed.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/core/strings.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::sim {

std::optional<std::string> navmesh_file_beside(const std::string& mesh_path) {
  namespace fs = std::filesystem;
  const fs::path path(mesh_path);
  std::string name = path.stem().string();
  if (ends_with(name, ".basis")) name.resize(name.size() - 6);
  // X.basis.glb's own name first (habitat-sim replaces the mesh's extension)
  for (const char* tail : {".basis.navmesh", ".navmesh"}) {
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
    // a file baked with other settings (another agent) is not this run's
    // navmesh: baked again, as habitat-sim 0.2.3 recomputes it then
    if (out.navmesh->settings() != settings) {
      // the differences beyond the file's float32 rounding
      std::vector<ConfigDifference> differ;
      for (ConfigDifference& d : config_differences(config_to_json(settings), config_to_json(out.navmesh->settings()),
                                                    "navmesh")) {
        const bool rounding = d.here.is_number() && d.there.is_number() &&
                              std::abs(d.here.get<double>() - d.there.get<double>()) < 1e-5;
        if (!rounding) differ.push_back(std::move(d));
      }
      std::string first = differ.empty() ? std::string("a setting")
                                         : cat(differ.front().path, " is ", differ.front().here.dump(), " here but ",
                                               differ.front().there.dump(), " in the file");
      log_warn(*file, ": baked with other settings (", first, differ.size() > 1 ? cat("; ", differ.size() - 1, " more") : "",
               "): baking the scene's navmesh instead");
      out.navmesh.reset();
      out.file.clear();
    }
  }
  if (out.navmesh) {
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
