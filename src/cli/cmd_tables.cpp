// stegnav tables: the paper's tables and figures from run folders.
#include <cstdio>

#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/tables.hpp"
#include "stegnav/results/trajectory_map.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kTablesHelp = R"HELP(usage: stegnav tables RUN_DIR... [--sweep SWEEP_DIR] [--trajectories N] --out DIR

Regenerates the paper's tables from result files only (each run folder's
manifest.json, subtasks.jsonl and episodes.jsonl; summaries are recomputed):
  main_results   SR and SPL overall and per modality for every RUN_DIR not
                 run under the objectnav protocol (Table 1)
  objectnav      SR and SPL of the objectnav-protocol runs (Table 2)
  ablation       the sweep's configs none, sg, sg+qig, sg+qig+ofg, full (Table 3)
  ablation_targets  (not in the paper) the sweep on first and repeated targets
  ablation_paired   (not in the paper) each step of the sweep compared subtask
                 by subtask: gained, lost, McNemar p, SPL difference and its CI
  errors         failed subtasks per primary cause (the error-analysis figure)
each as DIR/<name>.csv, .md and .tex (booktabs), plus DIR/errors.png and
DIR/sr_spl.png. A table without runs is not written. The paper's own figures
are rows labelled "paper (reported)". The Markdown is printed to stdout.
For each RUN_DIR with traces/, bird's-eye trajectory maps of chosen subtasks
(the first success, the first failure of each error category) go to
DIR/trajectories/<run folder>/<scene>__<episode>_<index>.png; they need the
run's scenes (its manifest's scenes_dir), and are skipped with a warning
without them. See docs/evaluation.md.

options:
  --sweep SWEEP_DIR   a stegnav sweep folder (sweep.json and one run folder a config)
  --trajectories N    trajectory maps a run, at most (default 6; 0 = none)
  --out DIR           folder for the tables (created when missing)
)HELP";

}  // namespace

int run_tables(const Arguments& arguments) {
  Args args("stegnav tables", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kTablesHelp);
    return 0;
  }
  const std::string sweep = args.value("--sweep").value_or("");
  const std::string out = args.required("--out");
  const int trajectories = args.integer("--trajectories", static_cast<int>(results::kDefaultTrajectoryMaps));
  if (trajectories < 0) throw Error(cat("stegnav tables: --trajectories = ", trajectories, ": must be >= 0"));
  const std::vector<std::string> runs = args.positionals();
  args.finish();
  if (runs.empty() && sweep.empty()) {
    throw Error("stegnav tables: expected run folders and/or --sweep SWEEP_DIR (see stegnav tables --help)");
  }
  const results::TablesOutput output = results::write_tables(runs, sweep, out);
  std::printf("%s", output.markdown.c_str());
  std::fprintf(stderr, "tables: wrote %zu files to %s\n", output.files.size(), out.c_str());
  // the maps need traces and scenes, not only result files: a run without them only warns
  const results::TrajectoryMapsOutput maps =
      results::write_trajectory_maps(runs, out, static_cast<size_t>(trajectories));
  for (const std::string& warning : maps.warnings) std::fprintf(stderr, "tables: warning: %s\n", warning.c_str());
  if (!maps.files.empty()) {
    std::fprintf(stderr, "tables: wrote %zu trajectory maps to %s/trajectories\n", maps.files.size(), out.c_str());
  }
  return 0;
}

}  // namespace stegnav::cli
