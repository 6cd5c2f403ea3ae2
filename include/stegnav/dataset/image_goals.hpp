#pragma once
// Image goals of an instance: cameras that see it, rendered to PNG, posed and
// kept as GOAT-Bench's image-goal generator does (goat-bench's
// iin_generator.py and pose_sampler.py, branch add_croco_encoder_and_scripts;
// docs/datasets.md cites the lines):
//  - the agent stands on a ring around the object's centre, radius 0.5, 1.0,
//    1.5 or 2.0 m, at one of 36 directions 10 degrees apart, where the
//    island's navmesh lies right under that point (2.5 m below the object's
//    centre at most);
//  - the camera stands U(0.8, 1.4) m above that floor (inside the agent's
//    1.41 m cylinder; GOAT-Bench draws up to 1.5), an integer HFOV in
//    [60, 120], yaw and pitch at the object's centre each jittered by up to
//    5 degrees;
//  - a camera is kept when the object's whole box lies in the frame, its
//    object coverage (the visible fraction of object_visibility.hpp: pixels
//    showing it over pixels it would cover with nothing in front) exceeds
//    min_object_coverage, and its frame coverage exceeds GOAT-Bench's
//    size-dependent line, frame_coverage_at_zero + frame_coverage_per_m2 x
//    the box's surface area (0.02 for a point, 0.60 for 25 m2), first at a
//    preview size, then at the full size.
// The kept camera's RGB image is written as
// <content_dir>/<relative_dir>/<object id>_<k>.png; the ImageGoal stores
// the pose in GOAT-Bench's fields and that relative path in image_path.
#include <random>
#include <string>
#include <vector>

#include "stegnav/dataset/generation_scene.hpp"
#include "stegnav/sim/renderer.hpp"

namespace stegnav::dataset {

struct ImageGoalConfig {
  int width_px = 512, height_px = 512;                // GOAT-Bench's image size
  int min_hfov_deg = 60, max_hfov_deg = 120;          // GOAT-Bench's integer range
  std::vector<double> ring_radii_m = {0.5, 1.0, 1.5, 2.0};  // the agent's distance to the object's centre
  int ring_directions = 36;                           // directions on a ring (10 degrees apart)
  double min_camera_height_m = 0.8, max_camera_height_m = 1.4;  // above the floor, inside the agent's cylinder
  double aim_jitter_deg = 5.0;                        // yaw and pitch off the object's centre, at most
  double min_object_coverage = 0.7;                   // share of the object seen, in [0, 1]
  double frame_coverage_at_zero = 0.02;               // GOAT-Bench's keep line: frame coverage above
  double frame_coverage_per_m2 = 0.0232;              // at_zero + per_m2 x the box's surface area
  int preview_px = 96;                                // preview width and height for the coverage test
  int tries = 80;                                     // cameras tried per instance
  int images_per_instance = 3;                        // image goals kept per instance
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
