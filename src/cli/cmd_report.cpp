// stegnav report: a static HTML site from run folders.
#include <chrono>
#include <cstdio>

#include "args.hpp"
#include "commands.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/report_site.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kReportHelp = R"HELP(usage: stegnav report RUN_DIR... --out DIR [--no-maps]

Writes a static site that opens from file:// (no server, no network) to read
runs subtask by subtask:
  DIR/index.html   each run's manifest, SR and SPL overall and per modality,
                   failed subtasks by error category, the paper's tables
                   across the runs (also as CSV/Markdown/LaTeX/PNG in
                   DIR/tables/), and a table of every subtask that sorts on a
                   header click and filters by modality, success and error
                   category
  DIR/<run>/<scene>__<episode>_<index>.html
                   one page a subtask: the query (text or reference image),
                   the bird's-eye trajectory map and the agent's own map, and
                   every decision in order with its prompts, the images the
                   VLM was shown, its replies, the parsed decision, the
                   ground-truth identity of the chosen node and the path
<run> is the run folder's name (_2, _3, ... when two are alike). Pictures are
copied into DIR/<run>/images/. The prompt images need `eval --trace-images`;
a run without traces or images still gets its pages, saying what is missing.
The trajectory maps need the run's scenes (its manifest's scenes_dir). Run
from where the eval ran when the manifest's paths are relative. See
docs/report.md.

options:
  --out DIR    folder for the site (created when missing; files in it are overwritten)
  --no-maps    do not draw the ground-truth trajectory maps (no scene is loaded)
)HELP";

}  // namespace

int run_report(const Arguments& arguments) {
  Args args("stegnav report", arguments);
  if (args.flag("--help")) {
    std::printf("%s", kReportHelp);
    return 0;
  }
  results::ReportOptions options;
  options.trajectory_maps = !args.flag("--no-maps");
  const std::string out = args.required("--out");
  const std::vector<std::string> runs = args.positionals();
  args.finish();
  if (runs.empty()) throw Error("expected run folders (see stegnav report --help)");
  const auto started = std::chrono::steady_clock::now();
  const results::ReportOutput output = results::write_report(runs, out, options);
  for (const std::string& warning : output.warnings) std::fprintf(stderr, "report: warning: %s\n", warning.c_str());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::fprintf(stderr, "report: %zu runs, %zu subtask pages, %zu pictures in %.1f s\n", output.runs, output.pages,
               output.images, seconds);
  std::printf("%s\n", output.index.c_str());
  return 0;
}

}  // namespace stegnav::cli
