#pragma once
// `stegnav perception bench`: the detector measured as an open-vocabulary
// detector is measured (docs/perception.md, "Measuring the detector"). Per
// scene, seeded short sequences of views taken on the navmesh as the agent
// takes them (a turn or a step between views), rendered with the eval's
// renderer, run through the detector the eval builds, and scored against the
// instance buffer (detection_scoring.hpp).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stegnav/eval/detection_scoring.hpp"
#include "stegnav/eval/episode_runner.hpp"
#include "stegnav/eval/eval_config.hpp"
#include "stegnav/perception/detection.hpp"

namespace stegnav::eval {

// The least visible size of a truth box: its visible pixels' share of the
// frame, (10 / 640)² (16 pixels of a 256x256 frame); smaller ones are ignored.
constexpr double kMinTruthShare = (10.0 * 10.0) / (640.0 * 640.0);

struct PerceptionBenchOptions {
  std::string scenes_dir;   // searched recursively for *.glb (not *.semantic.glb)
  int views_per_scene = 200;     // >= 1
  int views_per_sequence = 5;    // views of one sequence (a turn or a step apart), >= 1
  EvalConfig config;             // camera, body, renderer, detector
  std::uint64_t seed = 1;        // poses and detector noise
};

// The detector the bench measures: the one the eval runs on `scene` (the
// profile's detector section).
std::unique_ptr<perception::Detector> make_bench_detector(const EvalConfig& config, const SceneResources& scene);

// The scene meshes under `dir`, recursively: every *.glb but *.semantic.glb,
// sorted. Throws stegnav::Error naming the folder when it is missing or holds
// none.
std::vector<std::string> find_scene_meshes(const std::string& dir);

struct PerceptionBenchReport {
  std::vector<std::string> scenes;        // the meshes, in order
  int views_per_sequence = 0;
  long sequences = 0;
  std::uint64_t seed = 0;
  float min_confidence = 0.0f;            // the operating point (the scene graph's)
  DetectionScores scores;
  double detector_cpu_ms_per_frame = 0.0;  // process CPU time in detect() (in milliseconds)
  double render_cpu_ms_per_frame = 0.0;    // process CPU time to render a view (in milliseconds)
  double scene_load_s = 0.0;               // loading the scenes and their navmeshes (wall, in seconds)
  double wall_s = 0.0;                     // the whole bench (in seconds)
};

// Called after each view: views done and in all.
using BenchProgress = std::function<void(long done, long total)>;

// Throws stegnav::Error for bad options or scenes (one line naming them).
PerceptionBenchReport run_perception_bench(const PerceptionBenchOptions& options, const BenchProgress& progress = {});

}  // namespace stegnav::eval
