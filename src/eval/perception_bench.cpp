#include "stegnav/eval/perception_bench.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <set>

#include "stegnav/core/elapsed.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/instance_pixels.hpp"
#include "stegnav/core/strings.hpp"
#include "stegnav/perception/detector_config.hpp"
#include "stegnav/sim/agent_body.hpp"
#include "stegnav/sim/renderer.hpp"

namespace stegnav::eval {
namespace {

namespace fs = std::filesystem;

// a uniform draw in [0, 1) from 53 bits of the generator (no std:: distribution)
double uniform01(std::mt19937_64* rng) { return static_cast<double>((*rng)() >> 11) * 0x1.0p-53; }

// What the views of every scene add up to.
struct BenchTotals {
  std::vector<ScoredView> views;
  std::uint32_t sequences = 0;  // numbered over all scenes: each sequence its own noise
  double detector_cpu_s = 0.0;
  double render_cpu_s = 0.0;
  double load_s = 0.0;
};

// One scene's part of the bench.
struct SceneRun {
  const SceneResources* scene = nullptr;
  perception::Detector* detector = nullptr;
  sim::Renderer* renderer = nullptr;
  std::set<std::string> detectable;  // the detector's vocabulary less the structural categories
};

// The truth boxes of a frame: its visible instances of detectable categories.
std::vector<TruthBox> truth_of(const sim::Frame& frame, const SceneRun& run, InstancePixelGroups* groups) {
  groups->group(frame.instance, frame.depth);
  const double min_px = kMinTruthShare * frame.instance.width() * frame.instance.height();
  std::vector<TruthBox> truth;
  for (const InstancePixels& pixels : groups->instances()) {
    const auto category = run.scene->instance_category.find(perception::InstanceId{pixels.id});
    if (category == run.scene->instance_category.end() || run.detectable.count(category->second) == 0) continue;
    truth.push_back({pixels.id, category->second, pixels.box, pixels.area_px < min_px});
  }
  return truth;
}

// Renders and detects one view, and adds it to the totals.
void take_view(const Camera& camera, const perception::NoiseKey& noise, const SceneRun& run, sim::Frame* frame,
               InstancePixelGroups* groups, BenchTotals* totals) {
  const double render_start = process_cpu_seconds();
  run.renderer->render(camera, frame);
  totals->render_cpu_s += process_cpu_seconds() - render_start;
  perception::DetectorInput input;
  input.rgb = &frame->rgb;
  input.depth = &frame->depth;
  input.camera = &camera;
  input.instance = &frame->instance;
  input.instance_category = &run.scene->instance_category;
  input.noise = noise;
  const double detect_start = process_cpu_seconds();
  const std::vector<Detection> detections = run.detector->detect(input);
  totals->detector_cpu_s += process_cpu_seconds() - detect_start;
  ScoredView view;
  view.width_px = camera.intrinsics.width_px;
  view.height_px = camera.intrinsics.height_px;
  view.sequence = totals->sequences;
  view.truth = truth_of(*frame, run, groups);
  for (const Detection& d : detections) view.detections.push_back({d.category, d.confidence, d.box});
  totals->views.push_back(std::move(view));
}

// The scene's views: sequences from random points of its largest island, a
// random heading, a turn or a step between views.
void bench_scene(const std::string& mesh, const PerceptionBenchOptions& options, const sim::RenderConfig& render,
                 const std::function<void()>& view_done, BenchTotals* totals) {
  const EvalConfig& config = options.config;
  const auto load_start = std::chrono::steady_clock::now();
  const SceneResources scene =
      load_scene_resources(mesh, config.navmesh,
                           config.navmesh_source == "bake" ? sim::NavMeshSource::bake : sim::NavMeshSource::automatic,
                           config.detector.structural_categories);
  totals->load_s += seconds_since(load_start);
  if (scene.navmesh->islands().empty()) throw Error(cat(mesh, ": no navigable floor"));
  const std::unique_ptr<perception::Detector> detector = make_bench_detector(config, scene);
  const std::unique_ptr<sim::Renderer> renderer = sim::make_renderer(config.simulator.renderer, scene.caster, render);
  SceneRun run{&scene, detector.get(), renderer.get(), {}};
  const std::set<std::string> structural(config.detector.structural_categories.begin(),
                                         config.detector.structural_categories.end());
  for (const std::string& category : config.detector.vocabulary) {
    if (structural.count(category) == 0) run.detectable.insert(category);
  }
  sim::NavMeshQuery query(scene.navmesh);
  std::mt19937_64 rng(options.seed ^ (scene.scene_key * 0x9E3779B97F4A7C15ull));
  sim::Frame frame;
  InstancePixelGroups groups;
  for (int done = 0; done < options.views_per_scene; ++totals->sequences) {
    const std::optional<Vec3f> start = query.random_point(&rng, 0, 100);
    if (!start) throw Error(cat(mesh, ": no navigable point drawn in 100 tries"));
    const double yaw_deg = 360.0 * uniform01(&rng) - 180.0;
    sim::AgentBody body(&query, config.simulator.body, sim::AgentState{*start, yaw_deg, config.camera_pitch_deg});
    for (int v = 0; v < options.views_per_sequence && done < options.views_per_scene; ++v, ++done) {
      // a blocked step turns instead
      if (v > 0 && (uniform01(&rng) < 0.5 || !body.apply(Action::move_forward).moved)) body.apply(Action::turn_left);
      Camera camera;
      camera.intrinsics = config.simulator.camera;
      camera.pose = body.camera_pose();
      const perception::NoiseKey noise{options.seed, totals->sequences, static_cast<std::uint32_t>(v), 0, scene.scene_key};
      take_view(camera, noise, run, &frame, &groups, totals);
      view_done();
    }
  }
}

}  // namespace

std::unique_ptr<perception::Detector> make_bench_detector(const EvalConfig& config, const SceneResources& /*scene*/) {
  return perception::make_detector(config.detector);
}

std::vector<std::string> find_scene_meshes(const std::string& dir) {
  std::error_code error;
  if (!fs::is_directory(dir, error)) throw Error(cat(dir, ": no such folder"));
  std::vector<std::string> meshes;
  for (fs::recursive_directory_iterator it(dir, fs::directory_options::skip_permission_denied, error), end;
       !error && it != end; it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (it->is_regular_file(error) && ends_with(name, ".glb") && !ends_with(name, ".semantic.glb")) {
      meshes.push_back(it->path().string());
    }
  }
  if (error) throw Error(cat(dir, ": cannot list: ", error.message()));
  if (meshes.empty()) throw Error(cat(dir, ": no scenes (no *.glb other than *.semantic.glb under it)"));
  std::sort(meshes.begin(), meshes.end());
  return meshes;
}

PerceptionBenchReport run_perception_bench(const PerceptionBenchOptions& options, const BenchProgress& progress) {
  const auto started = std::chrono::steady_clock::now();
  if (options.views_per_scene < 1) throw Error(cat("--views = ", options.views_per_scene, ": must be >= 1"));
  if (options.views_per_sequence < 1) {
    throw Error(cat("views per sequence = ", options.views_per_sequence, ": must be >= 1"));
  }
  options.config.simulator.validate();
  PerceptionBenchReport report;
  report.scenes = find_scene_meshes(options.scenes_dir);
  report.views_per_sequence = options.views_per_sequence;
  report.seed = options.seed;
  report.min_confidence = options.config.stegnav.scene_graph.min_confidence;
  sim::RenderConfig render = options.config.simulator.render;
  render.threads = 1;  // as the eval renders a view (one episode a thread): CPU time is the frame's

  const long total = static_cast<long>(report.scenes.size()) * options.views_per_scene;
  BenchTotals totals;
  totals.views.reserve(static_cast<size_t>(total));
  const std::function<void()> view_done = [&] {
    if (progress) progress(static_cast<long>(totals.views.size()), total);
  };
  for (const std::string& mesh : report.scenes) bench_scene(mesh, options, render, view_done, &totals);
  report.sequences = totals.sequences;
  report.detector_cpu_ms_per_frame = 1e3 * totals.detector_cpu_s / static_cast<double>(totals.views.size());
  report.render_cpu_ms_per_frame = 1e3 * totals.render_cpu_s / static_cast<double>(totals.views.size());
  report.scene_load_s = totals.load_s;
  ScoringSettings scoring;
  scoring.min_confidence = report.min_confidence;
  report.scores = score_detections(totals.views, scoring);
  report.wall_s = seconds_since(started);
  return report;
}

}  // namespace stegnav::eval
