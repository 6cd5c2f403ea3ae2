#pragma once
// What the agent receives, and nothing more: RGB-D views with their camera
// poses, the detector's output for each view, and the body's own pose. No
// instance ids, no categories from the simulator, no object positions.
#include <vector>

#include "stegnav/core/camera.hpp"
#include "stegnav/core/detection.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav {

// The body's pose as its odometry reports it (the robot knows where it is).
struct BodyPose {
  Vec3f position_m = Vec3f::Zero();  // feet, on the floor (in world metres)
  double yaw_deg = 0.0;              // heading; 0 looks along -z, positive turns left
};

// One RGB-D frame and what the detector found in it.
struct View {
  Camera camera;                       // intrinsics and world pose of this frame
  RgbImage rgb;                        // colour
  DepthImage depth;                    // z-depth (in metres), 0 = no hit
  std::vector<Detection> detections;   // the detector's output, most confident first
};

struct Observation {
  BodyPose pose;            // where the body stands
  std::vector<View> views;  // one view after an action, seven in a look-around
  bool collided = false;    // the last move_forward met an obstacle (a bump sensor); it may have moved some
};

}  // namespace stegnav
