#pragma once
// View points of a goal instance, as HM3D's ObjectNav and GOAT-Bench make
// them: points of a lattice (spacing_m, aligned on the object's centre)
// within distance_m of the object's footprint where the navmesh is, at each
// surface of it under the object; each with the IoU measured by rendering.
//
// IoU here (docs/datasets.md): from a camera camera_height_m above the view
// point, turned (yaw and pitch) towards the object's box centre, the
// object's visible fraction (object_visibility.hpp): pixels showing it over
// pixels it would cover with nothing in front of it. A view point is kept
// when that is at least min_iou and at least min_visible_px pixels show it.
#include <vector>

#include "stegnav/core/camera.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/object_visibility.hpp"
#include "stegnav/sim/navmesh.hpp"

namespace stegnav::dataset {

struct ViewPointConfig {
  double spacing_m = 0.25;         // lattice spacing (in metres)
  double distance_m = 1.0;         // largest horizontal distance to the object's footprint (in metres)
  double camera_height_m = 1.5;    // IoU camera above the floor (AgentBodyConfig::sensor_height_m)
  CameraIntrinsics camera{128, 128, 90.0};  // the IoU camera
  double min_iou = 0.1;            // least visible fraction kept, in [0, 1]
  int min_visible_px = 16;         // least object pixels (of the IoU camera) kept
  double max_floor_below_m = 2.0;  // navmesh surfaces up to this far below the object's base count
};

// A lattice point where the agent can stand: on the navmesh's surface.
struct ViewCell {
  Vec3f position_m = Vec3f::Zero();
  int island = -1;  // NavMesh::islands() index
};

// Every lattice point around `box` with navmesh under it at a height from
// box.min.y - max_floor_below_m to box.min.y + 0.2 m; a point over several
// such surfaces gives one cell for each.
std::vector<ViewCell> view_cells(const sim::NavMesh& navmesh, const Box3f& box, const ViewPointConfig& config);

// The IoU camera of a view point, and the view point with its measured IoU
// (the agent's rotation faces the box centre, a yaw only).
Camera iou_camera(const Vec3f& position_m, const Box3f& box, const ViewPointConfig& config);
ViewPoint measure_view_point(const ObjectVisibility& object, const Vec3f& position_m, const ViewPointConfig& config,
                             bool* kept);

}  // namespace stegnav::dataset
