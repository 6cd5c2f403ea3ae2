// The furnished house as one mesh: floors, ceilings, walls, lintels, then
// the furniture, each part its own semantic instance.
#include "stegnav/scene/house_mesh.hpp"

#include <cmath>

#include "house_mesh_builder.hpp"
#include "house_paint.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/scene/stairs.hpp"

namespace stegnav::scene {
namespace {

const Paint kOutsideWall{"wall exterior", Vec3f(0.78f, 0.76f, 0.72f)};
const Paint kStairPaint{"stair wood", Vec3f(0.55f, 0.38f, 0.24f)};
const Paint kRailingPaint{"railing", Vec3f(0.25f, 0.22f, 0.2f)};

// Hands out instance ids in order and records their annotations.
class InstanceTable {
 public:
  std::uint32_t add(const std::string& category, int region_id) {
    const auto id = static_cast<std::uint32_t>(objects_.size() + 1);
    objects_.push_back(sim::SemanticObject{id, instance_color(id), category, region_id});
    return id;
  }
  sim::SemanticAnnotations take() { return sim::SemanticAnnotations(std::move(objects_)); }

 private:
  std::vector<sim::SemanticObject> objects_;
};

// The room on the -x/-z side (first) and on the +x/+z side (second) of a
// wall line through p, -1 for outside.
std::pair<int, int> rooms_beside(const FloorPlan& plan, const Vec2f& p_xz, bool along_x, int storey) {
  const Vec2f across = along_x ? Vec2f(0.0f, 0.05f) : Vec2f(0.05f, 0.0f);
  return {room_at(plan, p_xz - across, storey), room_at(plan, p_xz + across, storey)};
}

class HouseAssembler {
 public:
  HouseAssembler(const HouseLayout& layout, const FurnitureCatalog& catalog, const HouseMeshConfig& config)
      : layout_(layout), plan_(layout.plan), catalog_(catalog), config_(config) {}

  HouseMesh build() {
    for (const Room& room : plan_.rooms) add_room(room);
    const std::vector<StructureBox> boxes = structure_boxes(plan_, config_);
    for (const StructureBox& box : boxes) add_structure(box);
    add_stairs();
    for (size_t i = 0; i < layout_.objects.size(); ++i) add_object(layout_.objects[i], i);
    out_.mesh = builder_.take_mesh();
    out_.triangle_instance = builder_.take_instances();
    out_.semantics = ids_.take();
    return std::move(out_);
  }

 private:
  std::uint32_t material(const Paint& paint) { return builder_.material(paint.name, paint.base_color); }
  Paint room_wall_paint(int region_id) const {
    if (region_id < 0) return kOutsideWall;
    return wall_paint(plan_.rooms[region_id].type, config_.material_seed, region_id);
  }

  // floor slab (top at the storey's floor) and a downward-facing ceiling
  // over the interior; a stair room keeps them only where stairs.hpp says
  void add_room(const Room& room) {
    const bool stairs = room.type == RoomType::stairs;
    const Rect2 r = stairs ? stair_room_floor(plan_, room.storey) : room.rect;
    const float floor_y = plan_.floor_y(room.storey);
    const std::uint32_t floor_id = ids_.add("floor", room.region_id);
    const std::uint32_t floor = material(floor_paint(room.type, config_.material_seed, room.region_id));
    Box3f slab;
    slab.min_m = Vec3f(r.x0, floor_y - config_.floor_thickness_m, r.z0);
    slab.max_m = Vec3f(r.x1, floor_y, r.z1);
    builder_.box(slab, {floor, floor, floor, floor, floor, floor}, kAllFaces, floor_id);
    out_.room_floor_instance.push_back(floor_id);

    const std::uint32_t ceiling_id = ids_.add("ceiling", room.region_id);
    const Rect2 in = stairs ? stair_room_ceiling(plan_, room.storey, config_.wall_thickness_m)
                            : r.inflated(-0.5f * config_.wall_thickness_m);
    const float y = floor_y + config_.wall_height_m;
    // counter-clockwise seen from below: the normal points down
    builder_.quad(Vec3f(in.x0, y, in.z0), Vec3f(in.x1, y, in.z0), Vec3f(in.x1, y, in.z1), Vec3f(in.x0, y, in.z1),
                  material(ceiling_paint()), ceiling_id);
    out_.room_ceiling_instance.push_back(ceiling_id);
  }

  // a wall or lintel box, each long side painted for the room it faces; no
  // bottom face for walls (they stand on the slabs), no end caps for lintels
  // (they sit between wall ends)
  void add_structure(const StructureBox& box) {
    bool along_x = true;
    std::pair<int, int> sides;
    if (box.wall >= 0) {
      const WallSegment& wall = plan_.walls[box.wall];
      along_x = std::fabs(wall.from_xz.y() - wall.to_xz.y()) < 1e-3f;
      sides = {wall.room_a, wall.room_b};
    } else {
      const Door& door = plan_.doors[box.door];
      along_x = door.along_x;
      sides = rooms_beside(plan_, door.center_xz, along_x, door.storey);
    }
    const int region = sides.first >= 0 ? sides.first : sides.second;
    const std::uint32_t id = ids_.add("wall", region);
    const std::uint32_t low = material(room_wall_paint(sides.first));
    const std::uint32_t high = material(room_wall_paint(sides.second));
    const std::uint32_t cap = material(room_wall_paint(region));
    std::array<std::uint32_t, 6> faces{cap, cap, cap, cap, cap, cap};
    faces[along_x ? neg_z : neg_x] = low;
    faces[along_x ? pos_z : pos_x] = high;
    unsigned mask = kAllFaces & ~face_bit(neg_y);
    if (box.wall < 0) mask = kAllFaces & ~(along_x ? face_bit(neg_x) | face_bit(pos_x) : face_bit(neg_z) | face_bit(pos_z));
    builder_.box(box.box_m, faces, mask, id);
    out_.structure_instance.push_back(id);
  }

  // each storey's stair (steps and landing) one instance of its stair room,
  // dividers as walls, railings as railings
  void add_stairs() {
    std::vector<std::uint32_t> stair_id(plan_.storeys, 0);
    for (const StairPart& part : stair_parts(plan_, config_.wall_thickness_m)) {
      const int region = plan_.stair_rooms.at(part.storey);
      std::uint32_t id = 0;
      Paint paint = kStairPaint;
      if (part.kind == StairPart::Kind::stair) {
        if (stair_id[part.storey] == 0) stair_id[part.storey] = ids_.add("stair", region);
        id = stair_id[part.storey];
      } else if (part.kind == StairPart::Kind::divider) {
        id = ids_.add("wall", region);
        paint = room_wall_paint(region);
      } else {
        id = ids_.add("railing", region);
        paint = kRailingPaint;
      }
      const std::uint32_t m = material(paint);
      builder_.box(part.box_m, {m, m, m, m, m, m}, kAllFaces, id);
    }
  }

  void add_object(const PlacedObject& object, size_t index) {
    if (object.item == nullptr) throw Error(cat("house mesh: object ", index, " has no catalog item"));
    const TriangleMesh& model = catalog_.model(*object.item);
    if (model.triangle_count() == 0) throw Error(cat("house mesh: ", object.item->id, ": the model is empty"));
    const std::uint32_t id = ids_.add(object.item->category, object.region_id);
    builder_.model(model, object.item, object.yaw_deg, object.base_m, id);
    out_.object_instance.push_back(id);
  }

  const HouseLayout& layout_;
  const FloorPlan& plan_;
  const FurnitureCatalog& catalog_;
  const HouseMeshConfig& config_;
  HouseMeshBuilder builder_;
  InstanceTable ids_;
  HouseMesh out_;
};

}  // namespace

std::uint32_t instance_color(std::uint32_t id) {
  STEGNAV_CHECK(id >= 1 && id < (1u << 24), cat("instance id ", id, " has no colour"));
  // an odd multiplier is a bijection mod 2^24: distinct, and never black for id != 0
  return (id * 0x9E3779u) & 0xFFFFFFu;
}

HouseMesh build_house_mesh(const HouseLayout& layout, const FurnitureCatalog& catalog, const HouseMeshConfig& config) {
  config.validate();
  const FloorPlan& plan = layout.plan;
  if (plan.storeys > 1 && std::fabs(plan.storey_height_m - (config.wall_height_m + config.floor_thickness_m)) > 1e-4f) {
    throw Error(cat("house mesh: the plan's storeys are ", plan.storey_height_m, " m apart, the walls and slabs ",
                    config.wall_height_m + config.floor_thickness_m, " m"));
  }
  return HouseAssembler(layout, catalog, config).build();
}

std::vector<Box3f> instance_bounds(const HouseMesh& house) {
  std::vector<Box3f> bounds(house.semantics.objects().size() + 1);
  const TriangleMesh& mesh = house.mesh;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t id = house.triangle_instance[t];
    if (id >= bounds.size()) bounds.resize(id + 1);
    for (int corner = 0; corner < 3; ++corner) bounds[id].extend(mesh.positions_m[mesh.indices[3 * t + corner]]);
  }
  return bounds;
}

}  // namespace stegnav::scene
