#pragma once
// Pinhole camera in the Habitat convention. The camera frame is OpenGL's:
// x right, y up, the optical axis along -z. Pixels are square.
#include "stegnav/core/geometry.hpp"

namespace stegnav {

struct CameraIntrinsics {
  int width_px = 256;      // image width (in pixels)
  int height_px = 256;     // image height (in pixels)
  double hfov_deg = 90.0;  // horizontal field of view (in degrees), in (0, 180)

  // Focal length (in pixels) implied by the width and the HFOV.
  double focal_px() const;
  // Throws stegnav::Error naming the bad value.
  void validate() const;
};

struct CameraPose {
  Vec3f position_m = Vec3f::Zero();  // optical centre in the world (in metres)
  double yaw_deg = 0.0;              // rotation about +y; 0 looks along -z
  double pitch_deg = 0.0;            // rotation about the camera x axis; > 0 looks up
};

struct Camera {
  CameraIntrinsics intrinsics;
  CameraPose pose;

  // Rotation taking camera-frame vectors into the world frame.
  Eigen::Matrix3f R_world_camera() const;
  // Unit optical axis in the world frame.
  Vec3f forward_world() const;
  // Direction through the centre of pixel (x_px, y_px), in the camera frame,
  // scaled so that its z component is -1: a ray parameter t along it is the
  // z-depth (in metres).
  Vec3f ray_camera(double x_px, double y_px) const;
};

}  // namespace stegnav
