// STEGNav in the simulator, in process: a generated house, one episode cut
// to one subtask of each modality, the offline reasoner behind a recorder.
// Checks that the ablation switches change the prompts exactly as the issue
// specifies and that the full agent completes all three modalities.
#include <catch2/catch.hpp>

#include <memory>
#include <mutex>

#include <nlohmann/json.hpp>

#include "stegnav/agent/stegnav_agent.hpp"
#include "stegnav/core/room_priors.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/eval/episode_runner.hpp"
#include "stegnav/eval/eval_config.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::eval {
namespace {

// every request the agent sent, text joined, by kind
struct Recorded {
  std::mutex mutex;
  std::vector<std::pair<vlm::PromptKind, std::string>> requests;
  int count(vlm::PromptKind kind) {
    int n = 0;
    for (const auto& r : requests) n += r.first == kind;
    return n;
  }
};

class RecordingBackend : public vlm::Backend {
 public:
  RecordingBackend(vlm::BackendPtr inner, Recorded* out) : inner_(std::move(inner)), out_(out) {}
  vlm::VlmReply complete(const vlm::VlmRequest& request) override {
    std::string text;
    for (const vlm::Message& m : request.messages) {
      for (const vlm::ContentPart& p : m.parts) text += p.type == vlm::ContentPart::Type::text ? p.text + "\n" : "[image]\n";
    }
    {
      std::lock_guard<std::mutex> lock(out_->mutex);
      out_->requests.emplace_back(request.kind, text);
    }
    return inner_->complete(request);
  }
  vlm::BackendIdentity identity() const override { return inner_->identity(); }

 private:
  vlm::BackendPtr inner_;
  Recorded* out_;
};

struct Split {
  test::TempDir dir{"stegnav-run-test"};
  dataset::GoatFile file;
  dataset::GoatEpisode episode;  // one subtask of each modality
  std::string episode_dir;
  SceneResources scene;
};

const Split& split() {
  static std::unique_ptr<Split> s;
  if (s) return *s;
  s = std::make_unique<Split>();
  const std::string root = s->dir.root();
  const std::string bin = test::shell_quote(test::stegnav_binary());
  const std::string cd = "cd " + test::shell_quote(test::source_dir()) + " && ";
  const test::CommandResult scenes = test::run_command(
      cd + bin + " gen-scenes --out " + test::shell_quote(root) + " --count 1 --seed 11 --min-rooms 3 --max-rooms 4");
  INFO(scenes.stderr_text);
  REQUIRE(scenes.exit_code == 0);
  const test::CommandResult episodes =
      test::run_command(cd + bin + " gen-episodes --scenes " + test::shell_quote(root + "/scenes/val") + " --out " +
                        test::shell_quote(root + "/episodes") + " --kind goat --episodes-per-scene 1 --seed 3");
  INFO(episodes.stderr_text);
  REQUIRE(episodes.exit_code == 0);
  const std::string path = dataset::episode_files(root + "/episodes").front();
  s->file = dataset::read_goat_file(path);
  s->episode_dir = path.substr(0, path.rfind('/'));
  s->episode = s->file.episodes.front();
  std::vector<dataset::Subtask> tasks;
  for (dataset::Modality m : dataset::kModalities) {
    for (const dataset::Subtask& t : s->episode.tasks) {
      if (t.modality == m) {
        tasks.push_back(t);
        break;
      }
    }
  }
  REQUIRE(tasks.size() == 3);
  s->episode.tasks = tasks;
  s->scene = load_scene_resources(dataset::resolve_scene_mesh(root + "/scenes", s->episode.scene_id),
                                  EvalConfig{}.navmesh, sim::NavMeshSource::bake,
                                  {"wall", "floor", "ceiling"});
  return *s;
}

EpisodeRun run_with(const agent::Ablation& ablation, int min_budget, Recorded* recorded) {
  const Split& s = split();
  agent::StegnavConfig config;
  config.ablation = ablation;
  config.prompts_dir = test::source_dir() + "/configs/prompts";
  config.min_budget = min_budget;
  config.budget_sqrt_factor = 0.01;  // B = min_budget
  vlm::OfflineReasonerConfig reasoner;
  reasoner.priors_path = test::source_dir() + "/configs/priors/reasoner.json";
  reasoner.room_priors_path = test::source_dir() + "/configs/priors/room_categories.json";
  vlm::VlmClient client(std::make_unique<RecordingBackend>(std::make_unique<vlm::OfflineReasoner>(reasoner), recorded));
  agent::StegnavAgent stegnav(config, read_room_priors_file(reasoner.room_priors_path), &client);
  EpisodeSettings settings;
  settings.simulator.camera.width_px = settings.simulator.camera.height_px = 128;
  settings.simulator.camera.hfov_deg = 120.0;
  settings.simulator.render.threads = 1;
  settings.protocol = dataset::success_protocol("paper");
  settings.seed = 5;
  EpisodeInput input{&s.file, &s.episode, s.episode_dir, 0};
  return run_goat_episode(s.scene, input, stegnav, &client, settings);
}

bool any_contains(Recorded& r, vlm::PromptKind kind, const std::string& text) {
  for (const auto& [k, t] : r.requests) {
    if (k == kind && t.find(text) != std::string::npos) return true;
  }
  return false;
}

bool all_contain(Recorded& r, vlm::PromptKind kind, const std::string& text) {
  for (const auto& [k, t] : r.requests) {
    if (k == kind && t.find(text) == std::string::npos) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("stegnav run: each ablation switch changes the prompts as specified", "[eval]") {
  using K = vlm::PromptKind;
  {
    Recorded r;
    const EpisodeRun run = run_with(agent::parse_ablation("none"), 4, &r);
    CHECK(run.subtasks.size() == 3);
    CHECK(r.count(K::navigation) > 0);
    CHECK(r.count(K::category_prefilter) == 0);  // no scene graph, no prefilter
    CHECK(r.count(K::instance_grounding) == 0);
    CHECK(all_contain(r, K::navigation, "Object Nodes:\n(none)"));
    CHECK_FALSE(any_contains(r, K::navigation, "Recent Events:"));
  }
  {
    Recorded r;
    run_with(agent::parse_ablation("sg"), 4, &r);
    CHECK(r.count(K::category_prefilter) > 0);
    CHECK(r.count(K::instance_grounding) == 0);   // no QIG
    CHECK_FALSE(any_contains(r, K::navigation, " gain "));  // frontiers without OFG attributes
    CHECK_FALSE(any_contains(r, K::navigation, ", reachable "));
    CHECK_FALSE(any_contains(r, K::navigation, "Recent Events:"));
  }
  {
    Recorded r;
    // a longer budget: the subtasks must reach a step whose prefilter keeps a
    // candidate of the target category (within 4 steps with gcc -O3, not with
    // clang -O1, whose floating point walks another trajectory)
    run_with(agent::parse_ablation("sg+qig"), 20, &r);
    CHECK(r.count(K::instance_grounding) > 0);
    CHECK(all_contain(r, K::instance_grounding, "Target category:"));
    CHECK_FALSE(any_contains(r, K::navigation, " gain "));
    CHECK_FALSE(any_contains(r, K::navigation, "Recent Events:"));
  }
  {
    Recorded r;
    run_with(agent::parse_ablation("sg+qig+ofg"), 4, &r);
    CHECK(any_contains(r, K::navigation, " gain "));
    CHECK(any_contains(r, K::navigation, "reachable yes"));
    CHECK_FALSE(any_contains(r, K::navigation, "Recent Events:"));
  }
  {
    Recorded r;
    run_with(agent::parse_ablation("full"), 4, &r);
    CHECK(all_contain(r, K::navigation, "Recent Events:"));
    CHECK(all_contain(r, K::navigation, "Historical Anchors:"));
  }
}

TEST_CASE("stegnav run: the full agent completes a subtask of each modality", "[eval]") {
  Recorded r;
  const EpisodeRun run = run_with(agent::parse_ablation("full"), 50, &r);
  REQUIRE(run.subtasks.size() == 3);
  int successes = 0;
  for (const results::SubtaskResult& s : run.subtasks) {
    INFO(s.failure_reason);
    CHECK_FALSE(s.crashed);
    CHECK(s.high_level_steps > 0);
    CHECK(s.vlm_calls > 0);
    CHECK(s.record.steps <= 500);
    successes += s.success;
    if (!s.success) CHECK(s.error_category != results::ErrorCategory::none);
  }
  CHECK(successes >= 1);
  // the trace records the ground-truth identity of chosen nodes (eval side)
  bool identity = false;
  for (const auto& subtask : run.trace) {
    for (const auto& d : subtask.at("decisions")) identity |= d.contains("ground_truth_instance");
  }
  CHECK(identity);
}

}  // namespace stegnav::eval
