#include "stegnav/eval/episode_runner.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <chrono>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/dataset/camera_rotation.hpp"
#include "stegnav/dataset/ids.hpp"
#include "stegnav/eval/error_analysis.hpp"
#include "stegnav/eval/oracle_agent.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::eval {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

nlohmann::json to_json(const agent::DecisionRecord& d) {
  nlohmann::json path = nlohmann::json::array();
  for (const Vec3f& p : d.path) path.push_back({p.x(), p.y(), p.z()});
  nlohmann::json j = {{"step", d.step},         {"goal", d.goal},         {"goal_kind", d.goal_kind},
                      {"outcome", d.outcome},   {"travelled_m", d.travelled_m}, {"actions", d.actions},
                      {"path", path},           {"prompts", d.prompts},   {"goal_category", d.goal_category}};
  if (d.goal_has_position) j["goal_position"] = {d.goal_position_m.x(), d.goal_position_m.y(), d.goal_position_m.z()};
  return j;
}

}  // namespace

SceneResources load_scene_resources(const std::string& mesh_path, const sim::NavMeshSettings& navmesh, sim::NavMeshSource navmesh_source,
                                    const std::vector<std::string>& structural_categories) {
  SceneResources r;
  r.mesh_path = mesh_path;
  sim::SceneAssetPtr asset = sim::load_scene(mesh_path);
  r.caster = std::make_shared<const sim::RayCaster>(asset);
  const sim::SceneNavMesh made = sim::navmesh_for_scene(asset->mesh, mesh_path, asset->name, navmesh, navmesh_source);
  r.navmesh = made.navmesh;
  r.navmesh_file = made.file;
  const std::set<std::string> structural(structural_categories.begin(), structural_categories.end());
  std::set<std::string> vocabulary;
  for (const sim::SemanticObject& object : asset->semantics.objects()) {
    r.instance_category[static_cast<perception::InstanceId>(object.id)] = object.category;
    vocabulary.insert(object.category);
  }
  r.vocabulary.assign(vocabulary.begin(), vocabulary.end());
  r.scene_key = perception::scene_noise_key(std::filesystem::path(mesh_path).stem().string());
  // instance boxes from the render triangles (works for real HM3D too)
  const TriangleMesh& mesh = asset->mesh;
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const std::uint32_t id = asset->instance_of_triangle(t);
    if (id == 0) continue;
    const sim::SemanticObject* object = asset->semantics.find(id);
    if (object == nullptr || structural.count(object->category)) continue;
    Box3f& box = r.object_boxes[id];
    for (int k = 0; k < 3; ++k) box.extend(mesh.positions_m[mesh.indices[3 * t + static_cast<size_t>(k)]]);
  }
  const Vec3f size = asset->bounds.size_m();
  r.area_m2 = static_cast<double>(size.x()) * size.z();
  return r;
}

Camera image_goal_camera(const dataset::ImageGoal& goal) {
  Camera camera;
  camera.intrinsics.width_px = goal.width_px;
  camera.intrinsics.height_px = goal.height_px;
  camera.intrinsics.hfov_deg = goal.hfov_deg;
  camera.pose = dataset::camera_pose_of(goal.position_m, goal.rotation_xyzw);
  return camera;
}

Query make_query(const dataset::GoatFile& file, const dataset::GoatEpisode& episode, size_t task,
                 const std::string& episode_dir, const GoalImageRenderer& render_goal) {
  const dataset::Subtask& subtask = episode.tasks.at(task);
  Query query;
  query.category = subtask.object_category;
  query.modality = static_cast<QueryModality>(static_cast<int>(subtask.modality));
  if (subtask.modality == dataset::Modality::object) return query;
  const std::vector<const dataset::GoalInstance*> instances = dataset::accepted_instances(file, episode, task);
  STEGNAV_CHECK(!instances.empty(), "an instance subtask without its instance");
  const dataset::GoalInstance& goal = *instances.front();
  if (subtask.modality == dataset::Modality::description) {
    query.description = goal.lang_desc;
    if (query.description.empty()) {
      throw Error(cat(dataset::episode_context(file, episode), "subtask ", task, ": instance ",
                      goal.object_id.str(), " has no lang_desc"));
    }
  } else {
    const dataset::ImageGoal& image = goal.image_goals.at(static_cast<size_t>(subtask.image_index));
    // the PNG beside the episode file is a cache of the render; GOAT-Bench's
    // files have none, only the camera
    const std::string cached = image.image_path.empty() ? "" : episode_dir + "/" + image.image_path;
    if (!cached.empty() && std::filesystem::is_regular_file(cached)) {
      query.reference_image = read_rgb_image(cached);
    } else {
      if (!cached.empty()) log_warn(cached, ": missing; the image goal is rendered from its camera instead");
      query.reference_image = render_goal(image_goal_camera(image));
    }
  }
  return query;
}

EpisodeRun run_goat_episode(const SceneResources& scene, const EpisodeInput& input, agent::NavigationAgent& agent,
                            vlm::VlmClient* client, const EpisodeSettings& settings) {
  const dataset::GoatFile& file = *input.file;
  const dataset::GoatEpisode& episode = *input.episode;
  EpisodeRun run;
  run.trace = nlohmann::json::array();
  sim::Simulator simulator(scene.caster, scene.navmesh, settings.simulator);
  const std::unique_ptr<perception::Detector> detector = perception::make_detector(settings.detector);
  sim::AgentState start;
  start.position_m = episode.start.position_m;
  start.yaw_deg = yaw_deg_from_quat(quat_from_xyzw(episode.start.rotation_xyzw));
  start.pitch_deg = settings.camera_pitch_deg;
  simulator.reset(start);
  EmbodimentConfig embodiment_config = settings.embodiment;
  embodiment_config.max_actions = settings.protocol.max_steps;
  SimEmbodiment body(&simulator, scene.caster, detector.get(), &scene.instance_category, embodiment_config,
                     settings.seed, input.episode_index, scene.scene_key);
  // d0 and the stop distance as Habitat measures them: on the navmesh
  sim::NavMeshQuery geodesic(scene.navmesh);
  // image goals without their PNG, rendered from their camera as GOAT-Bench
  // rendered them (its own HFOV and size); made on the first such goal
  std::unique_ptr<sim::Renderer> goal_renderer;
  const GoalImageRenderer render_goal = [&](const Camera& camera) {
    if (!goal_renderer) goal_renderer = sim::make_renderer(settings.simulator.renderer, scene.caster, settings.simulator.render);
    sim::Frame frame;
    goal_renderer->render(camera, &frame);
    return frame.rgb;
  };

  agent::EpisodeContext context;
  context.seed = settings.seed ^ (input.episode_index * 0x9E3779B97F4A7C15ull);
  context.scene_area_m2 = scene.area_m2;
  context.episode_label = cat(episode.scene_id, "/", episode.episode_id.str());
  agent.begin_episode(context);

  std::set<std::uint32_t> seen_before;
  std::set<std::uint32_t> reached_before;
  std::set<std::uint32_t> asked_before;  // goal instances of the earlier subtasks
  std::map<std::uint32_t, std::string> category_of;
  for (const auto& [id, category] : scene.instance_category) category_of[static_cast<std::uint32_t>(id)] = category;

  for (size_t t = 0; t < episode.tasks.size(); ++t) {
    const auto started = std::chrono::steady_clock::now();
    results::SubtaskResult result;
    result.record.scene_id = episode.scene_id;
    result.record.episode_id = episode.episode_id;
    result.record.subtask_index = static_cast<int>(t);
    result.record.modality = episode.tasks[t].modality;
    result.category = episode.tasks[t].object_category;
    const std::vector<const dataset::GoalInstance*> instances = dataset::accepted_instances(file, episode, t);
    const std::vector<Vec3f> goals = dataset::view_point_positions(instances);
    std::set<std::uint32_t> targets;
    for (const dataset::GoalInstance* g : instances) {
      if (const auto id = dataset::semantic_id_of(g->object_id)) targets.insert(*id);
    }
    result.repeated_target = std::any_of(targets.begin(), targets.end(),
                                         [&](std::uint32_t id) { return asked_before.count(id) > 0; });
    asked_before.insert(targets.begin(), targets.end());
    const Vec3f from = simulator.body().state().position_m;
    const double walked_before = simulator.body().path_length_m();
    result.record.d0_m = std::max(geodesic.distance_to_nearest(from, goals).value_or(kInfinity), 1e-6);
    const vlm::KindTotals vlm_before = client ? client->accounting().overall() : vlm::KindTotals{};
    body.begin_subtask();
    agent::SubtaskOutcome outcome;
    FailureEvidence evidence;
    bool out_of_vocabulary = false;
    try {
      if (!std::isfinite(result.record.d0_m)) {
        throw Error(cat(dataset::episode_context(file, episode), "subtask ", t,
                        ": no view point of the goal is reachable from the start"));
      }
      if (std::find(settings.detector.vocabulary.begin(), settings.detector.vocabulary.end(), result.category) ==
          settings.detector.vocabulary.end()) {
        // the robot's detector cannot name it: failed, with that reason (the
        // batch runner warns once a run)
        out_of_vocabulary = true;
        throw Error(cat("\"", result.category, "\" is not in the detector's vocabulary"));
      }
      Query query = make_query(file, episode, t, input.episode_dir, render_goal);
      if (query.modality == QueryModality::image) {
        // the detector runs on the goal image too: re-render its camera
        const dataset::ImageGoal& goal =
            instances.front()->image_goals.at(static_cast<size_t>(episode.tasks[t].image_index));
        query.reference_detections = body.detect_in(image_goal_camera(goal));
      }
      evidence.instance_query = query.instance_specific();
      if (auto* oracle = dynamic_cast<OracleAgent*>(&agent)) oracle->prepare(&simulator, goals);
      outcome = agent.run_subtask(query, body);
    } catch (const Error& e) {
      result.crashed = !out_of_vocabulary;
      result.failure_reason = e.what();
    }
    result.record.steps = body.actions();
    result.record.called_stop = body.stopped();
    result.record.path_length_m = simulator.body().path_length_m() - walked_before;
    result.record.stop_distance_m =
        geodesic.distance_to_nearest(simulator.body().state().position_m, goals).value_or(kInfinity);
    if (!std::isfinite(result.record.d0_m)) result.record.d0_m = 1e-6;
    const dataset::SubtaskScore score = dataset::score_subtask(result.record, settings.protocol);
    result.success = score.success && !result.crashed;
    result.spl = result.success ? score.spl : 0.0;
    result.high_level_steps = outcome.high_level_steps;
    if (client != nullptr) {
      const vlm::KindTotals after = client->accounting().overall();
      result.vlm_calls = static_cast<int>(after.calls - vlm_before.calls);
      result.prompt_tokens = after.prompt_tokens - vlm_before.prompt_tokens;
      result.completion_tokens = after.completion_tokens - vlm_before.completion_tokens;
      result.vlm_retries = static_cast<int>(after.retries - vlm_before.retries);
      result.vlm_fallbacks = static_cast<int>(after.fallbacks - vlm_before.fallbacks);
    }
    // the error analysis, after the fact
    nlohmann::json decisions = nlohmann::json::array();
    for (const agent::DecisionRecord& d : outcome.decisions) {
      nlohmann::json j = to_json(d);
      if (d.goal_kind == "object" && !d.goal_box.empty()) {
        const auto identity = identify_instance(d.goal_box, scene.object_boxes);
        evidence.decided_instances.push_back(identity);
        j["ground_truth_instance"] = identity ? nlohmann::json(*identity) : nlohmann::json(nullptr);
        j["ground_truth_category"] = identity ? category_of[*identity] : std::string();
        j["is_target"] = identity && targets.count(*identity) > 0;
      }
      decisions.push_back(std::move(j));
    }
    if (!result.success) {
      evidence.crashed = result.crashed;
      evidence.called_stop = result.record.called_stop;
      evidence.targets = targets;
      evidence.seen_now = body.seen_this_subtask();
      evidence.seen_before = seen_before;
      evidence.reached_before = reached_before;
      if (result.record.called_stop && !outcome.decisions.empty() && !evidence.decided_instances.empty() &&
          outcome.decisions.back().goal_kind == "object") {
        evidence.final_instance = evidence.decided_instances.back();
      }
      evidence.category_of = category_of;
      evidence.target_category = result.category;
      evidence.stop_distance_m = result.record.stop_distance_m;
      const FailureCause cause = classify_failure(evidence);
      result.error_category = out_of_vocabulary ? results::ErrorCategory::target_grounding_failure : cause.category;
      if (!result.crashed && !out_of_vocabulary) result.failure_reason = cause.reason;
    } else {
      reached_before.insert(targets.begin(), targets.end());
    }
    for (std::uint32_t id : body.seen_this_subtask()) seen_before.insert(id);
    result.wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    {
      std::vector<Vec3f> walked;
      std::optional<Vec3f> target;
      for (const agent::DecisionRecord& d : outcome.decisions) walked.insert(walked.end(), d.path.begin(), d.path.end());
      if (!instances.empty()) target = instances.front()->position_m;
      run.maps.push_back(agent.map_picture(walked, target));
    }
    run.trace.push_back({{"index", t},
                         {"category", result.category},
                         {"modality", std::string(dataset::to_string(result.record.modality))},
                         {"stop_reason", outcome.stop_reason},
                         {"targets", targets},
                         {"decisions", decisions}});
    run.subtasks.push_back(std::move(result));
  }
  return run;
}

}  // namespace stegnav::eval
