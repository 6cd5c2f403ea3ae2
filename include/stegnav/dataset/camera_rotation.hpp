#pragma once
// Cameras of episode files: GOAT-Bench stores a camera's rotation as a
// quaternion [x, y, z, w] = yaw about +y, then pitch about the camera's x
// axis (as core/camera.hpp's R_world_camera); these helpers convert both ways.
#include "stegnav/core/camera.hpp"
#include "stegnav/dataset/goat_episode.hpp"

namespace stegnav::dataset {

QuatXyzw camera_rotation_xyzw(double yaw_deg, double pitch_deg);
// The pose a stored camera describes (any roll is dropped).
CameraPose camera_pose_of(const Vec3f& position_m, const QuatXyzw& rotation_xyzw);

// Yaw that looks from `from` towards `to` (seen from above), in degrees.
double yaw_towards_deg(const Vec3f& from_m, const Vec3f& to_m);
// Pitch that looks from `from` at `to`, in degrees (> 0 up).
double pitch_towards_deg(const Vec3f& from_m, const Vec3f& to_m);

}  // namespace stegnav::dataset
