#pragma once
// Image goals of an instance: cameras that see it, rendered to PNG.
//
// A camera stands above a random point of the scene's island, distance_m
// from the object's centre, at camera_height_m above that floor, with a
// random HFOV; it looks at the object's centre (yaw jittered so the object
// is not always in the middle). It is kept when the object's whole box lies
// in the frame and its object coverage (the visible fraction of
// object_visibility.hpp: pixels showing it over pixels it would cover with
// nothing in front) is at least min_object_coverage, first at a preview
// size, then at the full size. The kept camera's RGB image is written as
// <content_dir>/<relative_dir>/<object id>_<k>.png; the ImageGoal stores
// the pose in GOAT-Bench's fields and that relative path in image_path.
#include <random>
#include <string>
#include <vector>

#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/sim/renderer.hpp"

namespace stegnav::dataset {

struct ImageGoalConfig {
  int width_px = 512, height_px = 512;      // GOAT-Bench's image size
  double min_hfov_deg = 60.0, max_hfov_deg = 120.0;  // GOAT-Bench's range
  double min_object_coverage = 0.7;         // share of the object seen, in [0, 1]
  double min_frame_coverage = 0.02;         // share of the image the object fills
  double min_distance_m = 0.6, max_distance_m = 2.5;  // camera to object centre, horizontally
  double min_camera_height_m = 0.8, max_camera_height_m = 1.4;  // above the floor, inside the agent's cylinder
  double yaw_jitter_share = 0.15;           // yaw jitter, as a share of the HFOV
  int preview_px = 96;                      // preview width and height for the coverage test
  int tries = 60;                           // cameras tried per instance
  int images_per_instance = 3;              // image goals kept per instance
};

// Where images go: <content_dir>/<relative_dir>/...; relative_dir is what
// image_path starts with (e.g. "abc/images").
struct ImageSink {
  std::string content_dir;
  std::string relative_dir;
};

// Up to images_per_instance image goals (none when no camera qualifies).
// `renderer` renders the scene's RGB images (embree).
std::vector<ImageGoal> make_image_goals(const GenerationScene& scene, const SceneGoal& goal,
                                        const ImageGoalConfig& config, const ImageSink& sink,
                                        sim::Renderer* renderer, std::mt19937_64* rng);

// "coffee machine_330" -> "coffee_machine_330": a file-name-safe object id.
std::string file_safe(const std::string& text);

}  // namespace stegnav::dataset
