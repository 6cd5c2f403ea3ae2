#include "stegnav/mapping/scene_graph.hpp"

#include <algorithm>

#include "stegnav/mapping/rooms.hpp"

namespace stegnav::mapping {

SceneGraph::SceneGraph(SceneGraphConfig config) : config_(std::move(config)) {
  config_.validate("scene graph config");
}

const ObjectNode* SceneGraph::find(ObjectId id) const {
  // nodes_ stays in id order (new ids are appended, merges erase)
  auto it = std::lower_bound(nodes_.begin(), nodes_.end(), id,
                             [](const ObjectNode& n, ObjectId v) { return to_int(n.id) < to_int(v); });
  return it != nodes_.end() && it->id == id ? &*it : nullptr;
}

std::vector<ObjectId> SceneGraph::neighbours(ObjectId id) const {
  const ObjectNode* self = find(id);
  if (self == nullptr) return {};
  std::vector<std::pair<float, ObjectId>> near;
  const Vec3f c = self->center();
  for (const ObjectNode& n : nodes_) {
    if (n.id == id) continue;
    const float d = (n.center() - c).norm();
    if (d <= config_.edge_radius_m) near.push_back({d, n.id});
  }
  std::sort(near.begin(), near.end(), [](const auto& a, const auto& b) {
    return a.first != b.first ? a.first < b.first : to_int(a.second) < to_int(b.second);
  });
  std::vector<ObjectId> out;
  out.reserve(near.size());
  for (const auto& entry : near) out.push_back(entry.second);
  return out;
}

std::vector<std::pair<ObjectId, ObjectId>> SceneGraph::edges() const {
  std::vector<std::pair<ObjectId, ObjectId>> out;
  for (size_t i = 0; i < nodes_.size(); ++i) {
    for (size_t j = i + 1; j < nodes_.size(); ++j) {
      if ((nodes_[i].center() - nodes_[j].center()).norm() <= config_.edge_radius_m) {
        out.push_back({nodes_[i].id, nodes_[j].id});
      }
    }
  }
  return out;
}

void SceneGraph::assign_rooms(const RoomMap& rooms) {
  for (ObjectNode& node : nodes_) {
    const std::optional<RoomId> room = rooms.room_near(node.center(), rooms.config().object_search_m);
    node.room = room ? rooms.room(*room).label : "";
  }
}

}  // namespace stegnav::mapping
