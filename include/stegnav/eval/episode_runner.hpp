#pragma once
// Runs one GOAT-Bench episode with an agent in the simulator: subtask after
// subtask from where the previous one ended, scores each under the
// protocol, and analyses each failure with ground truth.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "stegnav/agent/navigation_agent.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/metrics.hpp"
#include "stegnav/eval/sim_embodiment.hpp"
#include "stegnav/results/subtask_result.hpp"
#include "stegnav/perception/detector_config.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/simulator.hpp"
#include "stegnav/vlm/client.hpp"

namespace stegnav::eval {

// What a scene provides every episode in it, shared read-only by threads.
struct SceneResources {
  std::string mesh_path;
  sim::RayCasterPtr caster;
  std::shared_ptr<const sim::NavMesh> navmesh;     // the body walks and the metrics measure on it
  std::string navmesh_file;                        // the .navmesh read; empty when baked
  std::unordered_map<perception::InstanceId, std::string> instance_category;
  std::vector<std::string> vocabulary;                // categories of the scene
  std::uint64_t scene_key = 0;                        // the detector's NoiseKey::scene (scene_noise_key of the file stem)
  std::map<std::uint32_t, Box3f> object_boxes;        // non-structural instances' boxes (error analysis)
  double area_m2 = 0.0;                               // horizontal bounding-box area (the budget B)
};

// Loads the mesh + semantics and the navmesh (read beside the mesh or baked,
// as `navmesh_source` says).
SceneResources load_scene_resources(const std::string& mesh_path, const sim::NavMeshSettings& navmesh, sim::NavMeshSource navmesh_source,
                                    const std::vector<std::string>& structural_categories);

struct EpisodeSettings {
  sim::SimulatorConfig simulator;                  // the agent's camera and body
  double camera_pitch_deg = -30.0;                 // camera tilt at the episode start (paper: -30)
  perception::DetectorConfig detector;
  EmbodimentConfig embodiment;
  dataset::SuccessProtocol protocol;
  std::uint64_t seed = 0;
};

struct EpisodeInput {
  const dataset::GoatFile* file = nullptr;
  const dataset::GoatEpisode* episode = nullptr;
  std::string episode_dir;        // folder of the episode file (image goals are relative to it)
  std::uint64_t episode_index = 0;  // the episode's noise key (a hash of scene and episode id)
};

struct EpisodeRun {
  std::vector<results::SubtaskResult> subtasks;
  nlohmann::json trace;  // per subtask: decisions (prompts, replies, goals, paths)
  std::vector<RgbImage> maps;  // per subtask: the agent's bird's-eye map at its end (may be empty)
};

// `client` may be null for agents without a VLM. Throws stegnav::Error for
// bad input (unreadable image goal, start off the floor); the batch runner
// records it against the episode.
EpisodeRun run_goat_episode(const SceneResources& scene, const EpisodeInput& input, agent::NavigationAgent& agent,
                            vlm::VlmClient* client, const EpisodeSettings& settings);

// The camera an image goal was rendered from.
Camera image_goal_camera(const dataset::ImageGoal& goal);

// Renders the scene from a camera (an image goal's).
using GoalImageRenderer = std::function<RgbImage(const Camera& camera)>;

// The agent's query for subtask `task`. An image goal's picture is its PNG
// beside the episode file when there is one (our generator writes it, a
// cache), else rendered from the goal's camera (GOAT-Bench's files hold only
// the camera: position, rotation, HFOV, size) with `render_goal`; the camera
// itself never reaches the agent.
Query make_query(const dataset::GoatFile& file, const dataset::GoatEpisode& episode, size_t task,
                 const std::string& episode_dir, const GoalImageRenderer& render_goal);

}  // namespace stegnav::eval
