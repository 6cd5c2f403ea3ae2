#pragma once
// Constants and helpers the navmesh's sources share (private to src/sim):
// the polygon flags, areas and query limits of habitat-sim's PathFinder.
#include <DetourNavMesh.h>

#include <cstdint>

#include "stegnav/core/geometry.hpp"

namespace stegnav::sim::navmesh_detail {

// PathFinder's poly flags and areas: every polygon is ground and walkable;
// zero-area polygons are disabled (removeZeroAreaPolys).
constexpr unsigned short kPolyFlagWalk = 0x01;
constexpr unsigned short kPolyFlagDisabled = 0x04;
constexpr unsigned char kPolyAreaGround = 0;

// findNearestPoly's half-extents (x, y, z) in metres: PathFinder's polyPickExt
constexpr float kSnapHalfExtents_m[3] = {2.0f, 4.0f, 2.0f};
// dtNavMeshQuery's node pool and the corridor / straight-path buffers
constexpr int kMaxQueryNodes = 2048;
constexpr int kMaxPathPolys = 256;

inline Vec3f to_vec(const float* p) { return Vec3f(p[0], p[1], p[2]); }

}  // namespace stegnav::sim::navmesh_detail
