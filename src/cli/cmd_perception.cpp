// stegnav perception bench: the detector measured against the ground truth of
// rendered views, beside a real open-vocabulary detector's figures.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <optional>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/data_paths.hpp"
#include "stegnav/core/elapsed.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/eval/eval_config.hpp"
#include "stegnav/eval/perception_bench.hpp"
#include "stegnav/eval/perception_bench_report.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kPerceptionHelp = R"(usage: stegnav perception bench --scenes DIR [--views N] [--profile FILE] [--seed S] [--json]

Measures the detector the evaluation runs as an open-vocabulary detector is
measured (docs/perception.md, "Measuring the detector"). In every scene
found under DIR (recursively: each *.glb that is not a *.semantic.glb), N
views in sequences of 5 from random navigable points (a random heading; a
turn or a step between views, as the agent looks around and walks), rendered
as the eval renders them, are run through the detector and scored against the
instance buffer:
  AP@[.5:.95] and AP50 (COCO's 101-point AP, the mean over categories), the
  same for LVIS-like rare / common / frequent categories (seen in < 2 %,
  2-10 %, >= 10 % of the views), precision and recall by box size (small,
  medium, large: COCO's 32^2 and 96^2 of a 640x640 image, as shares of the
  frame), label accuracy, false positives per view, whether a miss or a wrong
  label persists into the next view of the object, and the detector's and the
  renderer's CPU time per frame; the targets of configs/perception_targets.json
  beside them.

options:
  --scenes DIR     folder holding the scenes (gen-scenes' <out>/scenes or any folder above meshes)
  --views N        views per scene (default 200)
  --profile FILE   the camera, body, renderer and detector (default configs/default.json)
  --seed S         poses and detector noise (default: the profile's seed)
  --json           one JSON object with every figure on stdout, instead of Markdown tables
stderr carries "progress:" lines (views done/total, rate, ETA; a bar on a terminal).
Bad input (no DIR, no scene in it, a bad option) is one line on stderr, exit 1.
)";

// "progress: views 120/600  85 views/s  ETA 0:00:05", a line at most every
// 10 s and the last; on a terminal one line redrawn in place
class ViewProgress {
 public:
  ViewProgress() : terminal_(::isatty(::fileno(stderr)) != 0), start_(std::chrono::steady_clock::now()) {}

  void operator()(long done, long total) {
    const double elapsed = seconds_since(start_);
    const bool last = done == total;
    if (!last && elapsed - last_draw_s_ < (terminal_ ? 0.2 : 10.0)) return;
    last_draw_s_ = elapsed;
    const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
    char eta[32] = "?";
    if (rate > 0.0) {
      const long long s = static_cast<long long>((total - done) / rate + 0.5);
      std::snprintf(eta, sizeof(eta), "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    }
    char line[160];
    std::snprintf(line, sizeof(line), "progress: views %ld/%ld  %.0f views/s  ETA %s", done, total, rate, eta);
    std::fprintf(stderr, terminal_ ? "\r%s\033[K%s" : "%s\n%s", line, terminal_ && last ? "\n" : "");
    std::fflush(stderr);
  }

 private:
  bool terminal_;
  std::chrono::steady_clock::time_point start_;
  double last_draw_s_ = -1e300;
};

int perception_bench(Args& args) {
  eval::PerceptionBenchOptions options;
  options.scenes_dir = args.required("--scenes");
  options.views_per_scene = args.integer("--views", options.views_per_scene);
  if (options.views_per_scene < 1) {
    throw Error(cat("--views = ", options.views_per_scene, ": must be >= 1"));
  }
  const std::string profile = args.value("--profile").value_or(resolve_data_path("configs/default.json"));
  const bool json = args.flag("--json");
  const std::optional<std::string> seed = args.value("--seed");
  args.finish();
  options.config = eval::read_eval_config_file(profile);
  options.seed = seed ? parse_seed(*seed, "--seed") : options.config.seed;
  const eval::PerceptionTargets targets =
      eval::read_perception_targets_file(resolve_data_path("configs/perception_targets.json"));

  ViewProgress progress;
  const eval::PerceptionBenchReport report = eval::run_perception_bench(options, std::ref(progress));
  const nlohmann::json out = eval::to_json(report, targets, {options.scenes_dir, profile, &options.config});
  if (json) {
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::printf("%s", eval::to_markdown(out).c_str());
  }
  return 0;
}

}  // namespace

int run_perception(const Arguments& arguments) {
  return run_subcommand("stegnav perception", arguments, kPerceptionHelp, {{"bench", perception_bench}});
}

}  // namespace stegnav::cli
