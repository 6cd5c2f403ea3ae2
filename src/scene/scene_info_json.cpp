// scene_info.json: writing, and strict reading with JsonFields.
#include <array>
#include <cmath>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::scene {
namespace {

using nlohmann::json;

// lengths rounded to 0.1 mm: short, stable numbers in the file
double round4(double v) { return std::round(v * 1e4) / 1e4; }
json xz(const Vec2f& p) { return json::array({round4(p.x()), round4(p.y())}); }
json xyz(const Vec3f& p) { return json::array({round4(p.x()), round4(p.y()), round4(p.z())}); }
json ref(const ObjectRef& r) { return {{"id", r.id}, {"category", r.category}}; }

json room_json(const RoomInfo& room) {
  json polygon = json::array();
  for (const Vec2f& p : room.polygon_xz) polygon.push_back(xz(p));
  return {{"region_id", room.region_id}, {"type", room.type}, {"polygon_xz", polygon},
          {"area_m2", round4(room.area_m2)}, {"floor_id", room.floor_id}, {"ceiling_id", room.ceiling_id},
          {"storey", room.storey},           {"floor_y_m", round4(room.floor_y_m)}};
}

json door_json(const DoorInfo& door) {
  return {{"room_a", door.room_a}, {"room_b", door.room_b}, {"center_xz", xz(door.center_xz)},
          {"along_x", door.along_x}, {"width_m", round4(door.width_m)}, {"storey", door.storey}};
}

json object_json(const ObjectInfo& o) {
  json next = json::array();
  for (const ObjectRef& r : o.next_to) next.push_back(ref(r));
  return {{"id", o.id}, {"category", o.category}, {"source", o.source}, {"item_id", o.item_id},
          {"item_name", o.item_name}, {"bbox_min", xyz(o.bounds_m.min_m)}, {"bbox_max", xyz(o.bounds_m.max_m)},
          {"region_id", o.region_id}, {"room_type", o.room_type}, {"color", o.color}, {"mount", o.mount},
          {"yaw_deg", round4(o.yaw_deg)}, {"on", ref(o.on)}, {"next_to", next}};
}

// A strict reader of one JSON object: every field required, none unknown.
class Fields {
 public:
  Fields(const json& object, const std::string& source, std::string path)
      : fields_(object, source, path), source_(source), path_(std::move(path)) {}

  template <typename T>
  T get(const char* key) {
    if (!fields_.has(key)) throw Error(cat(fields_.where(key), ": missing field"));
    T value{};
    fields_.read(key, &value);
    return value;
  }
  // A list of numbers of a fixed length.
  std::vector<double> numbers(const char* key, size_t count) {
    const auto values = get<std::vector<double>>(key);
    if (values.size() != count) throw Error(cat(fields_.where(key), ": expected ", count, " numbers"));
    return values;
  }
  Vec2f vec2(const char* key) {
    const auto v = numbers(key, 2);
    return Vec2f(static_cast<float>(v[0]), static_cast<float>(v[1]));
  }
  Vec3f vec3(const char* key) {
    const auto v = numbers(key, 3);
    return Vec3f(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
  }
  // Calls each(Fields&) for every element of the array of objects `key`.
  template <typename Each>
  void array(const char* key, Each&& each) {
    const json list = get<json>(key);
    if (!list.is_array()) throw Error(cat(fields_.where(key), ": expected an array, got ", list.dump()));
    for (size_t i = 0; i < list.size(); ++i) {
      Fields element(list[i], source_, cat(path_.empty() ? "" : path_ + ".", key, "[", i, "]"));
      each(element);
      element.finish();
    }
  }
  // The nested object `key` (kept alive by this reader).
  Fields object(const char* key) {
    stash_ = get<json>(key);
    return Fields(stash_, source_, cat(path_.empty() ? "" : path_ + ".", key));
  }
  void finish() const { fields_.finish(); }

 private:
  JsonFields fields_;
  std::string source_;
  std::string path_;
  json stash_;
};

ObjectRef read_ref(Fields& fields) {
  ObjectRef r;
  r.id = fields.get<std::uint32_t>("id");
  r.category = fields.get<std::string>("category");
  return r;
}

ObjectInfo read_object(Fields& f) {
  ObjectInfo o;
  o.id = f.get<std::uint32_t>("id");
  o.category = f.get<std::string>("category");
  o.source = f.get<std::string>("source");
  o.item_id = f.get<std::string>("item_id");
  o.item_name = f.get<std::string>("item_name");
  o.bounds_m.min_m = f.vec3("bbox_min");
  o.bounds_m.max_m = f.vec3("bbox_max");
  o.region_id = f.get<int>("region_id");
  o.room_type = f.get<std::string>("room_type");
  o.color = f.get<std::string>("color");
  o.mount = f.get<std::string>("mount");
  o.yaw_deg = f.get<double>("yaw_deg");
  Fields on = f.object("on");
  o.on = read_ref(on);
  on.finish();
  f.array("next_to", [&](Fields& r) { o.next_to.push_back(read_ref(r)); });
  return o;
}

}  // namespace

json scene_info_to_json(const SceneInfo& info) {
  json rooms = json::array(), doors = json::array(), objects = json::array();
  for (const RoomInfo& room : info.rooms) rooms.push_back(room_json(room));
  for (const DoorInfo& door : info.doors) doors.push_back(door_json(door));
  for (const ObjectInfo& object : info.objects) objects.push_back(object_json(object));
  return {{"format", kSceneInfoFormat}, {"scene", info.scene},
          {"wall_height_m", round4(info.wall_height_m)},
          {"storeys", info.storeys},  {"storey_height_m", round4(info.storey_height_m)},
          {"rooms", rooms},           {"doors", doors},       {"objects", objects}};
}

SceneInfo scene_info_from_json(const json& value, const std::string& source) {
  Fields top(value, source, "");
  const auto format = top.get<std::string>("format");
  if (format != kSceneInfoFormat) {
    throw Error(cat(source, ": format = \"", format, "\": expected \"", kSceneInfoFormat, "\""));
  }
  SceneInfo info;
  info.scene = top.get<std::string>("scene");
  info.wall_height_m = top.get<double>("wall_height_m");
  info.storeys = top.get<int>("storeys");
  info.storey_height_m = top.get<double>("storey_height_m");
  if (info.storeys < 1) throw Error(cat(source, ": storeys = ", info.storeys, ": must be >= 1"));
  top.array("rooms", [&](Fields& f) {
    RoomInfo room;
    room.region_id = f.get<int>("region_id");
    room.type = f.get<std::string>("type");
    for (const auto& p : f.get<std::vector<std::array<double, 2>>>("polygon_xz")) {
      room.polygon_xz.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]));
    }
    room.area_m2 = f.get<double>("area_m2");
    room.floor_id = f.get<std::uint32_t>("floor_id");
    room.ceiling_id = f.get<std::uint32_t>("ceiling_id");
    room.storey = f.get<int>("storey");
    room.floor_y_m = f.get<double>("floor_y_m");
    info.rooms.push_back(std::move(room));
  });
  top.array("doors", [&](Fields& f) {
    DoorInfo door;
    door.room_a = f.get<int>("room_a");
    door.room_b = f.get<int>("room_b");
    door.center_xz = f.vec2("center_xz");
    door.along_x = f.get<bool>("along_x");
    door.width_m = f.get<double>("width_m");
    door.storey = f.get<int>("storey");
    info.doors.push_back(door);
  });
  top.array("objects", [&](Fields& f) { info.objects.push_back(read_object(f)); });
  top.finish();
  return info;
}

void write_scene_info(const std::string& path, const SceneInfo& info) {
  write_json_file(path, scene_info_to_json(info));
}

SceneInfo read_scene_info(const std::string& path) { return scene_info_from_json(read_json_file(path), path); }

}  // namespace stegnav::scene
