#pragma once
// Private to src/scene: the geometry between rooms of a floor plan.
#include <vector>

#include "stegnav/scene/floor_plan.hpp"

namespace stegnav::scene {

// A stretch of wall two rooms share, long enough for a door.
struct SharedEdge {
  int room_a = -1, room_b = -1;
  bool along_x = true;  // the wall runs along x at z = line (else along z at x = line)
  float line = 0;       // the constant coordinate
  float from = 0, to = 0;  // the shared stretch along the wall
};

std::vector<SharedEdge> shared_edges(const std::vector<Room>& rooms, float min_length_m);

// Every room edge as wall segments, each stretch once, cut around the doors,
// with the rooms on either side. All of the plan's rooms are on one storey.
std::vector<WallSegment> wall_segments(const FloorPlan& plan);

}  // namespace stegnav::scene
