// stegnav eval / stegnav sweep: evaluate an agent over a split, or the five
// cumulative ablations side by side.
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/agent/agent_config.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/eval/batch_runner.hpp"
#include "stegnav/results/run_summary.hpp"
#include "stegnav/results/sweep_layout.hpp"
#include "stegnav/vlm/vlm_config.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kEvalHelp = R"(usage: stegnav eval --scenes DIR --episodes DIR --out DIR [options]

Runs an agent over every episode of a GOAT-Bench-format split (subtask after
subtask, each starting where the previous ended) and writes the run folder:
manifest.json, subtasks.jsonl (a line a subtask, flushed as it finishes),
episodes.jsonl, summary.json and traces/ (see docs/evaluation.md).

options:
  --config FILE        profile (configs/paper.json, configs/default.json); without
                       it the paper's defaults (1280x1280, HFOV 120, ...)
  --scenes DIR         folder holding the scenes (the split's scene ids resolve under it)
  --episodes DIR       the split folder (content/*.json.gz) or one episode file
  --out DIR            run folder (created; must be new unless --resume)
  --agent NAME         stegnav (default), frontier (no VLM) or oracle (ground-truth
                       shortest paths: an upper bound, labelled as such)
  --ablation NAME      none, sg, sg+qig, sg+qig+ofg or full (default: the profile's)
  --vlm NAME           offline (default), openai, or replay (the configured backend,
                       replayed from its cache)
  --vlm-base-url URL   OpenAI-compatible endpoint
  --vlm-model NAME     model name
  --protocol NAME      paper (1.0 m), goat-official (0.25 m) or objectnav
  --threads N          episodes in parallel (default: the profile's, 1)
  --seed S             run seed (default: the profile's)
  --shard i/N          run every N-th episode from the i-th (Slurm arrays; merge with stegnav merge)
  --resume             carry on an interrupted run in --out
  --first-episode-per-scene   only the first episode of each scene (the paper's ablation protocol)
  --max-episodes K     stop after K episodes (after the filters)
  --no-traces          do not write traces/
  --trace-images       also keep every prompt image (once each, traces/images/<sha256>.png),
                       named in the trace's calls ("image_files")

exit codes (README.md, "Bad input"):
  0  the run finished. An episode or subtask that failed on its input (start off
     the floor, unreachable goal, missing image goal, unloadable mesh) is recorded
     with crashed: true and its error in subtasks.jsonl / episodes.jsonl, counted
     in summary.json (crashed_subtasks, crashed_episodes), and named in one
     "warning:" line on stderr; the run goes on.
  1  error: one line on stderr naming the file, field or folder. Before any work
     (bad option, config field, episode file, missing mesh, unwritable --out)
     nothing is written; a write failure mid-run (full disk) keeps every line
     already written: free space and run again with --resume.
stderr also carries "progress:" lines (a bar on a terminal).
)";

constexpr const char* kSweepHelp = R"(usage: stegnav sweep --scenes DIR --episodes DIR --out DIR [options]

The five cumulative ablations of the paper's component study (none, sg,
sg+qig, sg+qig+ofg, full) on one split under the paper's protocol (the first
episode of each scene), one run folder each under --out, and --out/sweep.json
with their summaries side by side. Regenerate the table with
`stegnav tables --sweep DIR --out DIR`.

options: --config FILE, --vlm NAME, --vlm-base-url URL, --vlm-model NAME,
  --threads N, --seed S, --max-episodes K, --resume (as for stegnav eval)
)";

eval::EvalOptions read_common(Args* args, std::vector<std::string> command_line) {
  eval::EvalOptions options;
  if (const auto config = args->value("--config")) {
    options.config = eval::read_eval_config_file(*config);
    options.config_source = *config;
  }
  options.scenes_dir = args->required("--scenes");
  options.episodes_dir = args->required("--episodes");
  options.out_dir = args->required("--out");
  vlm::VlmOverrides overrides;
  overrides.vlm = args->value("--vlm");
  overrides.base_url = args->value("--vlm-base-url");
  overrides.model = args->value("--vlm-model");
  vlm::apply_vlm_overrides(overrides, &options.config.vlm);
  options.config.threads = args->integer("--threads", options.config.threads);
  if (options.config.threads < 1) throw Error("--threads must be >= 1");
  if (const auto seed = args->value("--seed")) {
    options.config.seed = parse_seed(*seed, "--seed");
    options.config.vlm.offline.seed = options.config.seed;
  }
  options.resume = args->flag("--resume");
  options.max_episodes = args->integer("--max-episodes", 0);
  options.command_line = std::move(command_line);
  return options;
}

std::vector<std::string> argv_of(const char* command, const Arguments& arguments) {
  std::vector<std::string> argv = {"stegnav", command};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return argv;
}

void print_summary(const std::string& out_dir, const results::RunSummary& summary) {
  const nlohmann::json j = results::to_json(summary);
  const int crashed = j.value("crashed_subtasks", 0);
  const std::string crashes = crashed > 0 ? cat(", ", crashed, " crashed (their errors are in subtasks.jsonl)") : "";
  std::printf("%s: %s subtasks, SR %.1f%%, SPL %.1f%% (profile %s, protocol %s)%s\n", out_dir.c_str(),
              j.at("subtasks").dump().c_str(), 100.0 * j.at("success_rate").get<double>(),
              100.0 * j.at("spl").get<double>(), summary.profile.c_str(), summary.metrics.protocol.name.c_str(),
              crashes.c_str());
}

}  // namespace

int run_eval(const Arguments& arguments) {
  Args args("stegnav eval", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kEvalHelp);
    return 0;
  }
  eval::EvalOptions options = read_common(&args, argv_of("eval", arguments));
  if (const auto agent = args.value("--agent")) {
    if (*agent != "stegnav" && *agent != "frontier" && *agent != "oracle") {
      throw Error(cat("--agent ", *agent, ": stegnav, frontier or oracle"));
    }
    options.config.agent = *agent;
  }
  if (const auto ablation = args.value("--ablation")) options.config.stegnav.ablation = agent::parse_ablation(*ablation);
  if (const auto protocol = args.value("--protocol")) options.config.protocol = *protocol;
  if (const auto shard = args.value("--shard")) options.shard = results::parse_shard(*shard);
  options.first_episode_per_scene = args.flag("--first-episode-per-scene");
  options.write_traces = !args.flag("--no-traces");
  options.trace_images = args.flag("--trace-images");
  args.finish();
  const results::RunSummary summary = eval::run_evaluation(options);
  print_summary(options.out_dir, summary);
  return 0;
}

int run_sweep(const Arguments& arguments) {
  Args args("stegnav sweep", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kSweepHelp);
    return 0;
  }
  const eval::EvalOptions common = read_common(&args, argv_of("sweep", arguments));
  args.finish();
  std::error_code created;
  std::filesystem::create_directories(common.out_dir, created);
  if (created) throw Error(cat(common.out_dir, ": cannot create the sweep folder: ", created.message()));
  for (const char* name : agent::kAblationNames) {
    eval::EvalOptions options = common;
    options.config.agent = "stegnav";
    options.config.protocol = "paper";
    options.config.stegnav.ablation = agent::parse_ablation(name);
    options.first_episode_per_scene = true;
    options.out_dir = common.out_dir + "/" + name;
    options.resume = common.resume && std::filesystem::exists(options.out_dir);
    std::fprintf(stderr, "sweep: %s\n", name);
    const results::RunSummary summary = eval::run_evaluation(options);
    print_summary(options.out_dir, summary);
  }
  results::write_sweep_json(common.out_dir, {{"scenes", common.scenes_dir}, {"episodes", common.episodes_dir},
                                          {"profile", common.config.profile}, {"vlm", common.config.vlm.backend}});
  std::printf("%s/sweep.json written\n", common.out_dir.c_str());
  return 0;
}

}  // namespace stegnav::cli
