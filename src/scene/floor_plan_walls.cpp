#include "floor_plan_walls.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace stegnav::scene {
namespace {

constexpr float kEps = 1e-3f;

struct Interval {
  float from, to;
};

// The edges of every room on lines of one orientation, keyed by the line.
std::map<long, std::pair<float, std::vector<Interval>>> edges_by_line(const std::vector<Room>& rooms, bool along_x) {
  std::map<long, std::pair<float, std::vector<Interval>>> lines;
  auto add = [&](float line, float from, float to) {
    auto& entry = lines[std::lround(line * 1000.0f)];
    entry.first = line;
    entry.second.push_back({from, to});
  };
  for (const Room& room : rooms) {
    const Rect2& r = room.rect;
    if (along_x) {
      add(r.z0, r.x0, r.x1);
      add(r.z1, r.x0, r.x1);
    } else {
      add(r.x0, r.z0, r.z1);
      add(r.x1, r.z0, r.z1);
    }
  }
  return lines;
}

int room_beside(const FloorPlan& plan, bool along_x, float line, float along, float side) {
  const Vec2f p = along_x ? Vec2f(along, line + side) : Vec2f(line + side, along);
  return room_at(plan, p, plan.rooms.front().storey);
}

bool in_door(const FloorPlan& plan, bool along_x, float line, float along) {
  for (const Door& door : plan.doors) {
    if (door.along_x != along_x) continue;
    const float door_line = along_x ? door.center_xz.y() : door.center_xz.x();
    const float door_along = along_x ? door.center_xz.x() : door.center_xz.y();
    if (std::fabs(door_line - line) < kEps && std::fabs(along - door_along) < 0.5f * door.width_m) return true;
  }
  return false;
}

void add_line_walls(const FloorPlan& plan, bool along_x, float line, const std::vector<Interval>& intervals,
                    std::vector<WallSegment>* out) {
  // elementary pieces between every interval end and door edge on this line
  std::vector<float> cuts;
  for (const Interval& i : intervals) {
    cuts.push_back(i.from);
    cuts.push_back(i.to);
  }
  for (const Door& door : plan.doors) {
    const float door_line = along_x ? door.center_xz.y() : door.center_xz.x();
    if (door.along_x != along_x || std::fabs(door_line - line) > kEps) continue;
    const float door_along = along_x ? door.center_xz.x() : door.center_xz.y();
    cuts.push_back(door_along - 0.5f * door.width_m);
    cuts.push_back(door_along + 0.5f * door.width_m);
  }
  std::sort(cuts.begin(), cuts.end());
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    const float a = cuts[k], b = cuts[k + 1];
    if (b - a < kEps) continue;
    const float mid = 0.5f * (a + b);
    const bool covered = std::any_of(intervals.begin(), intervals.end(),
                                     [&](const Interval& i) { return mid > i.from && mid < i.to; });
    if (!covered || in_door(plan, along_x, line, mid)) continue;
    const int room_a = room_beside(plan, along_x, line, mid, -0.05f);
    const int room_b = room_beside(plan, along_x, line, mid, +0.05f);
    const Vec2f from = along_x ? Vec2f(a, line) : Vec2f(line, a);
    const Vec2f to = along_x ? Vec2f(b, line) : Vec2f(line, b);
    // merge with the previous piece when it continues it with the same rooms
    if (!out->empty()) {
      WallSegment& last = out->back();
      if (last.room_a == room_a && last.room_b == room_b && (last.to_xz - from).norm() < kEps) {
        last.to_xz = to;
        continue;
      }
    }
    out->push_back(WallSegment{from, to, room_a, room_b, plan.rooms.front().storey});
  }
}

}  // namespace

std::vector<SharedEdge> shared_edges(const std::vector<Room>& rooms, float min_length_m) {
  std::vector<SharedEdge> edges;
  for (size_t i = 0; i < rooms.size(); ++i) {
    for (size_t j = i + 1; j < rooms.size(); ++j) {
      const Rect2& a = rooms[i].rect;
      const Rect2& b = rooms[j].rect;
      auto try_edge = [&](bool along_x, float line_a, float line_b, float a0, float a1, float b0, float b1) {
        if (std::fabs(line_a - line_b) > kEps) return;
        const float from = std::max(a0, b0), to = std::min(a1, b1);
        if (to - from >= min_length_m) {
          edges.push_back(SharedEdge{static_cast<int>(i), static_cast<int>(j), along_x, line_a, from, to});
        }
      };
      try_edge(false, a.x1, b.x0, a.z0, a.z1, b.z0, b.z1);
      try_edge(false, a.x0, b.x1, a.z0, a.z1, b.z0, b.z1);
      try_edge(true, a.z1, b.z0, a.x0, a.x1, b.x0, b.x1);
      try_edge(true, a.z0, b.z1, a.x0, a.x1, b.x0, b.x1);
    }
  }
  return edges;
}

std::vector<WallSegment> wall_segments(const FloorPlan& plan) {
  std::vector<WallSegment> walls;
  for (bool along_x : {true, false}) {
    for (const auto& [key, entry] : edges_by_line(plan.rooms, along_x)) {
      add_line_walls(plan, along_x, entry.first, entry.second, &walls);
    }
  }
  return walls;
}

}  // namespace stegnav::scene
