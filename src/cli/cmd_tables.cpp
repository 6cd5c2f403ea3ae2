// stegnav tables: the paper's tables and figures from run folders.
#include <cstdio>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/eval/tables.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kHelp = R"HELP(usage: stegnav tables RUN_DIR... [--sweep SWEEP_DIR] --out DIR

Regenerates the paper's tables from result files only (each run folder's
manifest.json, subtasks.jsonl and episodes.jsonl; summaries are recomputed):
  main_results   SR and SPL overall and per modality for every RUN_DIR not
                 run under the objectnav protocol (Table 1)
  objectnav      SR and SPL of the objectnav-protocol runs (Table 2)
  ablation       the sweep's configs none, sg, sg+qig, sg+qig+ofg, full (Table 3)
  errors         failed subtasks per primary cause (the error-analysis figure)
each as DIR/<name>.csv, .md and .tex (booktabs), plus DIR/errors.png and
DIR/sr_spl.png. A table without runs is not written. The paper's own figures
are rows labelled "paper (reported)". The Markdown is printed to stdout.
See docs/evaluation.md.

options:
  --sweep SWEEP_DIR   a stegnav sweep folder (sweep.json and one run folder a config)
  --out DIR           folder for the tables (created when missing)
)HELP";

}  // namespace

int run_tables(const Arguments& arguments) {
  Args args("stegnav tables", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kHelp);
    return 0;
  }
  const std::string sweep = args.value("--sweep").value_or("");
  const std::string out = args.required("--out");
  const std::vector<std::string> runs = args.positionals();
  args.finish();
  if (runs.empty() && sweep.empty()) {
    throw Error("stegnav tables: expected run folders and/or --sweep SWEEP_DIR (see stegnav tables --help)");
  }
  const eval::TablesOutput output = eval::write_tables(runs, sweep, out);
  std::printf("%s", output.markdown.c_str());
  std::fprintf(stderr, "tables: wrote %zu files to %s\n", output.files.size(), out.c_str());
  return 0;
}

}  // namespace stegnav::cli
