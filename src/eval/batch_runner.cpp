#include "stegnav/eval/batch_runner.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "stegnav/agent/frontier_agent.hpp"
#include "stegnav/agent/prompt_template.hpp"
#include "stegnav/agent/stegnav_agent.hpp"
#include "stegnav/core/data_paths.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/log.hpp"
#include "stegnav/core/room_priors.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/eval/episode_runner.hpp"
#include "stegnav/eval/oracle_agent.hpp"
#include "stegnav/eval/progress.hpp"
#include "stegnav/results/result_store.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/scene_loader.hpp"
#include "stegnav/core/sha256.hpp"
#include "stegnav/vlm/backend_factory.hpp"

namespace stegnav::eval {
namespace {

namespace fs = std::filesystem;

struct Job {
  std::shared_ptr<const dataset::GoatFile> file;
  size_t episode = 0;      // index in file->episodes
  std::string episode_dir;
  std::string mesh_path;
  std::uint64_t index = 0;  // the episode's noise key (episode_key)
};

// A stable 64-bit FNV-1a of the episode's name: its noise keys do not depend
// on which other episodes the split holds.
std::uint64_t episode_key(const dataset::GoatEpisode& e) {
  std::uint64_t h = 1469598103934665603ull;
  for (char c : e.scene_id + "/" + e.episode_id.str()) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

std::string trace_name(const dataset::GoatEpisode& e) {
  std::string name = fs::path(dataset::scene_file_of(e.scene_id)).stem().string() + "__" + e.episode_id.str();
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  return name + ".json";
}

results::EpisodeResult episode_line(const dataset::GoatEpisode& e, const std::vector<results::SubtaskResult>& subtasks,
                           double seconds, const std::string& error) {
  results::EpisodeResult r;
  r.key = results::EpisodeKey{e.scene_id, e.episode_id.str()};
  r.subtasks = static_cast<int>(subtasks.size());
  double spl = 0.0;
  for (const results::SubtaskResult& s : subtasks) r.successes += s.success, spl += s.spl;
  r.mean_spl = subtasks.empty() ? 0.0 : spl / subtasks.size();
  r.wall_seconds = seconds;
  r.crashed = !error.empty();
  r.error = error;
  return r;
}

// every subtask of a crashed episode, failed, with the error
std::vector<results::SubtaskResult> crashed_subtasks(const dataset::GoatEpisode& e, const std::string& error) {
  std::vector<results::SubtaskResult> results;
  for (size_t t = 0; t < e.tasks.size(); ++t) {
    results::SubtaskResult r;
    r.record.scene_id = e.scene_id;
    r.record.episode_id = e.episode_id;
    r.record.subtask_index = static_cast<int>(t);
    r.record.modality = e.tasks[t].modality;
    r.record.d0_m = 1e-6;
    r.record.stop_distance_m = std::numeric_limits<double>::infinity();
    r.category = e.tasks[t].object_category;
    r.crashed = true;
    r.error_category = results::ErrorCategory::execution_or_stopping_failure;
    r.failure_reason = error;
    results.push_back(r);
  }
  return results;
}

// std::filesystem's throwing overload would escape as an internal error
void create_folder(const std::string& path, const char* what) {
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path)) {
    throw Error(cat(path, ": cannot create ", what, ": ", ec ? ec.message() : "not a folder"));
  }
}

// One stderr line for each failure recorded against an episode (the run goes
// on): the episode that threw, or each subtask that did in an episode that
// carried on.
void warn_recorded_failures(const dataset::GoatEpisode& e, const std::vector<results::SubtaskResult>& results,
                            const std::string& error) {
  const std::string episode = cat("episode ", e.episode_id.str(), " of ", e.scene_id);
  if (!error.empty()) {
    log_warn(episode, " failed: ", error, " (recorded in episodes.jsonl and subtasks.jsonl; the run goes on)");
    return;
  }
  for (const results::SubtaskResult& r : results) {
    if (!r.crashed) continue;
    log_warn(episode, ", subtask ", r.record.subtask_index, " failed: ", r.failure_reason,
             " (recorded in subtasks.jsonl; the run goes on)");
  }
}

// One warning for each goal category the detector's vocabulary lacks: its
// subtasks are recorded as failed with that reason (episode_runner.cpp).
template <typename Jobs>
void warn_out_of_vocabulary(const Jobs& jobs, const std::vector<std::string>& vocabulary) {
  const std::set<std::string> known(vocabulary.begin(), vocabulary.end());
  std::map<std::string, int> missing;
  for (const auto& job : jobs) {
    for (const dataset::Subtask& task : job.file->episodes[job.episode].tasks) {
      if (known.count(task.object_category) == 0) ++missing[task.object_category];
    }
  }
  for (const auto& [category, count] : missing) {
    log_warn("goal category \"", category, "\" is not in the detector's vocabulary (detector.vocabulary): its ", count,
             " subtasks are recorded as failed");
  }
}

// The wall time and timed subtasks of the summary.json already in
// `run_dir`, into `summary`; nothing when there is none or it cannot be
// read (the summary is rewritten from the lines either way).
void keep_previous_clock(const std::string& run_dir, results::RunSummary* summary) {
  const std::string path = run_dir + "/" + results::kSummaryFile;
  if (!std::filesystem::is_regular_file(path)) return;
  try {
    const nlohmann::json previous = read_json_file(path);
    const nlohmann::json& timing = previous.at("timing");
    summary->wall_seconds = previous.at("wall_seconds").get<double>();
    summary->timed_subtasks = timing.value("timed_subtasks", summary->metrics.subtask_mean.count);
  } catch (const std::exception&) {
    // a summary cut short or from another version: this process's clock stands
  }
}

}  // namespace

// The config with its data paths resolved under the data root
// (core/data_paths.hpp): what the run loads; the manifest keeps the paths as
// the profile gave them.
EvalConfig with_resolved_paths(EvalConfig config) {
  config.stegnav.prompts_dir = resolve_data_path(config.stegnav.prompts_dir);
  config.stegnav.room_priors_path = resolve_data_path(config.stegnav.room_priors_path);
  config.vlm.offline.priors_path = resolve_data_path(config.vlm.offline.priors_path);
  config.vlm.offline.room_priors_path = resolve_data_path(config.vlm.offline.room_priors_path);
  return config;
}

// Every data file the run reads, by role, with its SHA-256: prompts, priors,
// episode files and scene files (mesh, semantic mesh, semantic.txt, a
// .navmesh read beside the mesh).
std::map<std::string, results::DataFile> data_files(const EvalConfig& config, const agent::PromptSet& prompts,
                                           const std::vector<std::string>& episode_files,
                                           const std::string& episodes_dir, const std::vector<std::string>& meshes,
                                           const std::string& scenes_dir) {
  std::map<std::string, results::DataFile> files;
  const auto add = [&](const std::string& role, const std::string& path) {
    files[role] = results::DataFile{path, file_sha256_hex(path)};
  };
  for (const auto& [name, hash] : prompts.hashes()) {
    files["prompt " + name] = results::DataFile{(fs::path(config.stegnav.prompts_dir) / name).string(), hash};
  }
  add("priors agent room_categories", config.stegnav.room_priors_path);
  if (config.agent == "stegnav" && config.vlm.backend == "offline") {
    add("priors offline reasoner", config.vlm.offline.priors_path);
    add("priors offline room_categories", config.vlm.offline.room_priors_path);
  }
  const auto relative = [](const std::string& path, const std::string& base) {
    return fs::path(path).lexically_relative(base).generic_string();
  };
  for (const std::string& path : episode_files) add("episodes " + relative(path, episodes_dir), path);
  for (const std::string& mesh : meshes) {
    const std::string stem = mesh.substr(0, mesh.size() - fs::path(mesh).extension().string().size());
    add("scene " + relative(mesh, scenes_dir), mesh);
    for (const char* sibling : {".semantic.glb", ".semantic.txt"}) {
      if (fs::is_regular_file(stem + sibling)) add("scene " + relative(stem + sibling, scenes_dir), stem + sibling);
    }
    // habitat-sim's stage config, whose up axis the loader follows
    if (const std::optional<std::string> stage = sim::stage_config_beside(mesh)) {
      add("scene " + relative(*stage, scenes_dir), *stage);
    }
    // the habitat-sim navmesh the metrics read instead of baking one
    if (config.navmesh_source == "auto") {
      if (const std::optional<std::string> navmesh = sim::navmesh_file_beside(mesh)) {
        add("scene " + relative(*navmesh, scenes_dir), *navmesh);
      }
    }
  }
  return files;
}

results::RunSummary run_evaluation(const EvalOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const EvalConfig config = with_resolved_paths(options.config);
  const dataset::SuccessProtocol protocol = dataset::success_protocol(config.protocol);
  if (!fs::is_directory(options.scenes_dir)) throw Error(cat(options.scenes_dir, ": scenes folder not found"));
  // the split: episode files, filtered by --first-episode-per-scene and --shard
  std::vector<Job> jobs;
  std::uint64_t global = 0;
  const std::vector<std::string> episode_files = dataset::episode_files(options.episodes_dir);
  for (const std::string& path : episode_files) {
    auto file = std::make_shared<const dataset::GoatFile>(dataset::read_goat_file(path));
    std::map<std::string, bool> scene_taken;
    for (size_t e = 0; e < file->episodes.size(); ++e, ++global) {
      const dataset::GoatEpisode& episode = file->episodes[e];
      if (options.first_episode_per_scene && scene_taken[episode.scene_id]) continue;
      scene_taken[episode.scene_id] = true;
      if (static_cast<int>(global % static_cast<std::uint64_t>(options.shard.count)) != options.shard.index) continue;
      Job job{file, e, fs::path(path).parent_path().string(), "", episode_key(episode)};
      job.mesh_path = dataset::resolve_scene_mesh(options.scenes_dir, episode.scene_id);
      jobs.push_back(std::move(job));
      if (options.max_episodes > 0 && static_cast<int>(jobs.size()) >= options.max_episodes) break;
    }
    if (options.max_episodes > 0 && static_cast<int>(jobs.size()) >= options.max_episodes) break;
  }
  // the run folder: manifest (checked on resume), store
  const agent::PromptSet prompts = agent::PromptSet::load(config.stegnav.prompts_dir);
  results::Manifest manifest = results::manifest_for_this_process(options.command_line);
  manifest.config = to_json(options.config);
  manifest.seeds = {{"run", config.seed}, {"vlm_offline", config.vlm.offline.seed}};
  manifest.vlm_backend = config.agent == "stegnav" ? config.vlm.backend : "none";
  manifest.vlm_model = config.vlm.backend == "offline" ? "offline-reasoner-v1" : config.vlm.model;
  manifest.protocol = protocol.name;
  manifest.profile = config.profile;
  manifest.agent = config.agent;
  manifest.ablation = config.agent == "stegnav" ? config.stegnav.ablation.name() : "";
  manifest.scenes_dir = options.scenes_dir;
  manifest.episodes_dir = options.episodes_dir;
  manifest.shard = options.shard;
  manifest.prompt_hashes = prompts.hashes();
  manifest.prompt_hashes["reask"] = vlm::reask_template_hash();
  {
    std::set<std::string> meshes;
    for (const Job& job : jobs) meshes.insert(job.mesh_path);
    manifest.files = data_files(config, prompts, episode_files, options.episodes_dir,
                                std::vector<std::string>(meshes.begin(), meshes.end()), options.scenes_dir);
  }
  create_folder(options.out_dir, "the run folder");
  if (options.resume && fs::exists(fs::path(options.out_dir) / "manifest.json")) {
    results::Manifest previous = results::read_manifest(options.out_dir);
    results::check_compatible(previous, manifest, results::Compatibility::resume, options.out_dir + "/manifest.json", "--resume");
    previous.resumes.push_back(results::ResumeEntry{results::iso8601_utc_now(), results::host_name(), options.command_line});
    manifest = previous;
  }
  results::ResultStore store(options.out_dir, options.resume ? results::OpenMode::resume : results::OpenMode::create);
  results::write_manifest(options.out_dir, manifest);
  if (options.write_traces) create_folder((fs::path(options.out_dir) / "traces").string(), "the traces folder");

  // what is left to do
  std::vector<Job> todo;
  size_t subtasks_total = 0;
  for (const Job& job : jobs) {
    const dataset::GoatEpisode& e = job.file->episodes[job.episode];
    subtasks_total += e.tasks.size();
    if (!store.episode_done(results::EpisodeKey{e.scene_id, e.episode_id.str()})) todo.push_back(job);
  }
  warn_out_of_vocabulary(jobs, config.detector.vocabulary);
  ProgressReporter progress(jobs.size(), subtasks_total);
  size_t resumed_subtasks = 0;
  {
    size_t successes = 0;
    double spl = 0.0;
    const std::vector<results::SubtaskResult> done = store.subtasks();
    for (const results::SubtaskResult& s : done) successes += s.success, spl += s.spl;
    progress.add_resumed(store.finished_episodes().size(), done.size(), successes, spl);
    resumed_subtasks = done.size();
  }

  // scenes are loaded once and shared read-only
  std::mutex scenes_mutex;
  std::map<std::string, std::shared_ptr<const SceneResources>> scenes;
  auto scene_for = [&](const std::string& mesh) {
    std::lock_guard<std::mutex> lock(scenes_mutex);
    auto& slot = scenes[mesh];
    if (!slot) {
      slot = std::make_shared<const SceneResources>(
          load_scene_resources(mesh, config.navmesh,
                               config.navmesh_source == "bake" ? sim::NavMeshSource::bake : sim::NavMeshSource::automatic,
                               config.detector.structural_categories));
    }
    return slot;
  };
  const RoomPriors priors = read_room_priors_file(config.stegnav.room_priors_path);
  EpisodeSettings settings;
  settings.simulator = config.simulator;
  settings.simulator.render.threads = 1;
  settings.camera_pitch_deg = config.camera_pitch_deg;
  settings.detector = config.detector;
  settings.embodiment = config.embodiment;
  settings.protocol = protocol;
  settings.seed = config.seed;

  // prompt images, content-addressed: each distinct image is written once
  std::mutex images_mutex;
  std::set<std::string> images_written;
  const fs::path images_dir = fs::path(options.out_dir) / "traces" / "images";
  if (options.trace_images) create_folder(images_dir.string(), "the trace images folder");
  agent::TraceImageSink image_sink = [&](const RgbImage& image) {
    std::string bytes(reinterpret_cast<const char*>(image.data()), image.values().size());
    bytes += cat(":", image.width(), "x", image.height());
    const std::string name = "images/" + sha256_hex(bytes) + ".png";
    std::lock_guard<std::mutex> lock(images_mutex);
    if (images_written.insert(name).second) write_rgb_png((fs::path(options.out_dir) / "traces" / name).string(), image);
    return name;
  };

  std::atomic<size_t> next{0};
  std::mutex error_mutex;
  std::string fatal;
  auto worker = [&] {
    // one VLM client and one agent a thread
    std::unique_ptr<vlm::VlmClient> client;
    agent::NavigationAgentPtr agent;
    try {
      if (config.agent == "frontier") {
        agent = std::make_unique<agent::FrontierAgent>(config.stegnav, priors);
      } else if (config.agent == "oracle") {
        agent = std::make_unique<OracleAgent>();
      } else {
        client = std::make_unique<vlm::VlmClient>(vlm::make_backend(config.vlm), config.vlm.prices);
        auto stegnav = std::make_unique<agent::StegnavAgent>(config.stegnav, priors, client.get());
        if (options.trace_images) stegnav->set_trace_image_sink(image_sink);
        agent = std::move(stegnav);
      }
    } catch (const Error& e) {
      std::lock_guard<std::mutex> lock(error_mutex);
      fatal = e.what();
      next = todo.size();
      return;
    }
    for (size_t k = next++; k < todo.size(); k = next++) {
      const Job& job = todo[k];
      const dataset::GoatEpisode& e = job.file->episodes[job.episode];
      const auto t0 = std::chrono::steady_clock::now();
      std::vector<results::SubtaskResult> results;
      std::string error;
      nlohmann::json trace;
      std::vector<RgbImage> maps;
      try {
        const std::shared_ptr<const SceneResources> scene = scene_for(job.mesh_path);
        EpisodeInput input{job.file.get(), &e, job.episode_dir, job.index};
        EpisodeRun run = run_goat_episode(*scene, input, *agent, client.get(), settings);
        results = std::move(run.subtasks);
        trace = std::move(run.trace);
        maps = std::move(run.maps);
      } catch (const std::exception& ex) {
        error = ex.what();
        results = crashed_subtasks(e, error);
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      try {
        // the trace first: an episode is done (its episodes.jsonl line) only
        // with its trace, so a trace lost to a full disk is re-run on --resume
        if (options.write_traces && !trace.is_null()) {
          write_json_file((fs::path(options.out_dir) / "traces" / trace_name(e)).string(),
                          {{"scene", e.scene_id}, {"episode", e.episode_id.str()}, {"subtasks", trace}});
          const std::string stem = trace_name(e).substr(0, trace_name(e).size() - 5);
          for (size_t m = 0; m < maps.size(); ++m) {
            if (!maps[m].empty()) {
              write_rgb_png((fs::path(options.out_dir) / "traces" / (stem + "_map" + std::to_string(m) + ".png")).string(),
                        maps[m]);
            }
          }
        }
        for (const results::SubtaskResult& r : results) {
          store.append_subtask(r);
          progress.subtask_done(r.success, r.spl);
        }
        store.append_episode(episode_line(e, results, seconds, error));
        progress.episode_done();
        warn_recorded_failures(e, results, error);
      } catch (const Error& ex) {
        std::lock_guard<std::mutex> lock(error_mutex);
        fatal = ex.what();  // the store failed (full disk, ...): stop, keep what is written
        next = todo.size();
        return;
      }
    }
  };
  const int threads = std::max(1, std::min<int>(config.threads, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
  progress.finish();
  if (!fatal.empty()) throw Error(fatal);

  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  results::RunSummary summary = results::summarise_run(store.subtasks(), store.episodes(), protocol, config.profile, wall);
  // the clock ran for this process only: its rate is over what it ran
  summary.timed_subtasks -= std::min(summary.timed_subtasks, resumed_subtasks);
  // a resume that found nothing left to run keeps the clock of the process
  // that finished the run (stegnav sweep --resume over finished configs)
  if (options.resume && todo.empty()) keep_previous_clock(options.out_dir, &summary);
  results::write_run_summary(options.out_dir, summary);
  return summary;
}

}  // namespace stegnav::eval
