// Checking a built house with the simulator: visibility, intersections, rooms.
#include "stegnav/scene/house_validation.hpp"

#include <chrono>
#include <map>

#include "house_visibility.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh_raster.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::scene {
namespace {

constexpr double kRoomSampling_m = 0.05;  // the room check's navmesh samples

Box3f shrunk(const Box3f& box, float by_m) {
  Box3f out;
  out.min_m = box.min_m + Vec3f::Constant(by_m);
  out.max_m = box.max_m - Vec3f::Constant(by_m);
  return out;
}

// Overlap with positive volume (touching faces do not count).
bool overlap(const Box3f& a, const Box3f& b) {
  return !a.empty() && !b.empty() && (a.min_m.array() < b.max_m.array()).all() &&
         (b.min_m.array() < a.max_m.array()).all();
}

// The mesh without textures and UVs: what ray casting needs, cheaper to copy.
TriangleMesh geometry_only(const TriangleMesh& mesh) {
  TriangleMesh out;
  out.positions_m = mesh.positions_m;
  out.indices = mesh.indices;
  out.triangle_material = mesh.triangle_material;
  out.materials = mesh.materials;
  for (Material& material : out.materials) material.texture = -1;
  return out;
}

std::string name_of(const HouseLayout& layout, const HouseMesh& house, int object) {
  return cat("object ", object, " (", layout.objects[object].item->category, ", id ", house.object_instance[object], ")");
}

// (b): objects against walls and lintels, and against each other.
void check_intersections(const HouseLayout& layout, const HouseMesh& house, const HouseMeshConfig& mesh_config,
                         const HouseValidationConfig& config, std::vector<HouseProblem>* problems) {
  const std::vector<StructureBox> structure = structure_boxes(layout.plan, mesh_config);
  const std::vector<Box3f> bounds = instance_bounds(house);
  const float tolerance = static_cast<float>(config.overlap_tolerance_m);
  const auto& objects = layout.objects;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Box3f box = shrunk(bounds[house.object_instance[i]], tolerance);
    const int room = objects[i].region_id;
    for (size_t k = 0; k < structure.size(); ++k) {
      if (!overlap(box, structure[k].box_m)) continue;
      const char* what = structure[k].wall >= 0 ? "wall" : "lintel";
      const int which = structure[k].wall >= 0 ? structure[k].wall : structure[k].door;
      problems->push_back({HouseCheck::object_hits_wall, static_cast<int>(i), static_cast<int>(k), room,
                           cat(name_of(layout, house, static_cast<int>(i)), ": intersects ", what, " ", which)});
    }
    for (size_t j = i + 1; j < objects.size(); ++j) {
      if (objects[i].support == static_cast<int>(j) || objects[j].support == static_cast<int>(i)) continue;
      if (!overlap(box, shrunk(bounds[house.object_instance[j]], tolerance))) continue;
      problems->push_back({HouseCheck::object_hits_object, static_cast<int>(i), static_cast<int>(j), room,
                           cat(name_of(layout, house, static_cast<int>(i)), ": intersects ",
                               name_of(layout, house, static_cast<int>(j)))});
    }
  }
}

// (c): every room has navmesh at its storey's floor level inside its walls
// and no pocket of it (outside the object footprints) off the largest
// island: the stairs must join the storeys.
void check_rooms(const HouseLayout& layout, const HouseMesh& house, const sim::NavMesh& navmesh,
                 const HouseMeshConfig& mesh_config, const HouseValidationConfig& config,
                 std::vector<HouseProblem>* problems) {
  const auto& rooms = layout.plan.rooms;
  const std::vector<Box3f> bounds = instance_bounds(house);
  auto under_object = [&](const Vec3f& p) {
    for (std::uint32_t id : house.object_instance) {
      const Box3f& b = bounds[id];
      if (p.x() >= b.min_m.x() && p.x() <= b.max_m.x() && p.z() >= b.min_m.z() && p.z() <= b.max_m.z() &&
          b.min_m.y() <= p.y() + 0.5f && b.max_m.y() >= p.y()) {
        return true;  // in its footprint, on its storey
      }
    }
    return false;
  };
  std::vector<size_t> total(rooms.size(), 0);
  std::vector<std::map<int, size_t>> pockets(rooms.size());  // per room: island -> samples, islands > 0
  const float inset = 0.5f * mesh_config.wall_thickness_m;
  const sim::NavMeshRaster raster(navmesh, sim::NavLattice::covering(navmesh.bounds_m(), kRoomSampling_m));
  raster.for_each([&](int i, int j, const sim::NavSample& sample) {
    const Vec3f p = raster.position_m(i, j, sample);
    const int storey = layout.plan.storey_at(p.y());
    if (std::abs(p.y() - layout.plan.floor_y(storey)) > config.floor_level_m || under_object(p)) return;
    for (size_t r = 0; r < rooms.size(); ++r) {
      if (rooms[r].storey != storey || !rooms[r].rect.contains(Vec2f(p.x(), p.z()), inset)) continue;
      ++total[r];
      if (sample.island != 0) ++pockets[r][sample.island];
      break;
    }
  });
  const double cell_m2 = raster.cell_area_m2();
  for (size_t r = 0; r < rooms.size(); ++r) {
    const std::string room = cat("room ", r, " (", to_string(rooms[r].type), ")");
    if (total[r] == 0) {
      problems->push_back({HouseCheck::room_not_navigable, -1, -1, static_cast<int>(r),
                           cat(room, ": no navigable floor inside its walls")});
      continue;
    }
    for (const auto& [island, nodes] : pockets[r]) {
      if (nodes * cell_m2 < config.max_pocket_m2) continue;
      problems->push_back({HouseCheck::room_cut_off, -1, -1, static_cast<int>(r),
                           cat(room, ": ", nodes, " of its ", total[r], " navigable samples (", nodes * cell_m2,
                               " m2, island ", island, ") are cut off from the largest island")});
    }
  }
}

}  // namespace

std::string to_string(HouseCheck check) {
  switch (check) {
    case HouseCheck::object_not_seen: return "object_not_seen";
    case HouseCheck::object_hits_wall: return "object_hits_wall";
    case HouseCheck::object_hits_object: return "object_hits_object";
    case HouseCheck::room_not_navigable: return "room_not_navigable";
    case HouseCheck::room_cut_off: return "room_cut_off";
  }
  return "unknown";
}

void HouseValidationConfig::validate() const {
  navmesh.validate();
  if (!(view_distance_m > 0.0 && view_distance_m <= 10.0)) {
    throw Error(cat("validation: view_distance_m = ", view_distance_m, ": must be in (0, 10]"));
  }
  if (!(camera_height_m > 0.0 && camera_height_m <= 3.0)) {
    throw Error(cat("validation: camera_height_m = ", camera_height_m, ": must be in (0, 3]"));
  }
  if (!(overlap_tolerance_m >= 0.0 && overlap_tolerance_m <= 0.1)) {
    throw Error(cat("validation: overlap_tolerance_m = ", overlap_tolerance_m, ": must be in [0, 0.1]"));
  }
  if (max_view_candidates < 1) throw Error(cat("validation: max_view_candidates = ", max_view_candidates, ": must be >= 1"));
  if (view_points_kept < 1) throw Error(cat("validation: view_points_kept = ", view_points_kept, ": must be >= 1"));
  if (!(max_pocket_m2 >= 0.0)) throw Error(cat("validation: max_pocket_m2 = ", max_pocket_m2, ": must be >= 0"));
  if (!(floor_level_m >= 0.0)) throw Error(cat("validation: floor_level_m = ", floor_level_m, ": must be >= 0"));
}

HouseValidation validate_house(const std::string& name, const HouseLayout& layout, const HouseMesh& house,
                               const HouseMeshConfig& mesh_config, const HouseValidationConfig& config) {
  config.validate();
  const auto start = std::chrono::steady_clock::now();
  HouseValidation out;
  out.caster = std::make_shared<const sim::RayCaster>(
      sim::make_scene_asset(name, geometry_only(house.mesh), house.triangle_instance, house.semantics),
      sim::BvhQuality::medium);
  check_intersections(layout, house, mesh_config, config, &out.problems);
  try {
    out.navmesh = sim::NavMesh::bake(out.caster->scene().mesh, config.navmesh, name);
  } catch (const Error& e) {
    for (const Room& room : layout.plan.rooms) {
      out.problems.push_back({HouseCheck::room_not_navigable, -1, -1, room.region_id, e.what()});
    }
  }
  out.view_points_m.resize(layout.objects.size());
  if (out.navmesh) {
    out.largest_island_m2 = out.navmesh->islands().empty() ? 0.0 : out.navmesh->islands().front().area_m2;
    check_rooms(layout, house, *out.navmesh, mesh_config, config, &out.problems);
    const std::vector<Box3f> bounds = instance_bounds(house);
    for (size_t i = 0; i < layout.objects.size(); ++i) {
      const std::uint32_t id = house.object_instance[i];
      out.view_points_m[i] = view_points_of(*out.caster, *out.navmesh, bounds[id], id, config);
      if (out.view_points_m[i].empty()) {
        out.problems.push_back({HouseCheck::object_not_seen, static_cast<int>(i), -1, layout.objects[i].region_id,
                                cat(name_of(layout, house, static_cast<int>(i)), ": no navigable view point within ",
                                    config.view_distance_m, " m sees it")});
      }
    }
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace stegnav::scene
