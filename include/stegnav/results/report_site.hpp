#pragma once
// `stegnav report RUN_DIR... --out DIR`: a static site that opens from
// file:// with no server and no network (docs/report.md):
//   DIR/index.html              the paper's tables across the runs, then one
//                               section a run with its sortable, filterable
//                               table of every subtask
//   DIR/tables/                 stegnav tables' CSV, Markdown, LaTeX and PNGs
//   DIR/assets/report.{css,js}  the style sheet and the script
//   DIR/<run>/<scene>__<episode>_<index>.html   one page a subtask
//   DIR/<run>/images/           the pictures those pages show (copied or drawn)
// <run> is the run folder's name (made unique with _2, _3, ...).
#include <string>
#include <vector>

namespace stegnav::results {

struct ReportOptions {
  bool trajectory_maps = true;  // draw the ground-truth trajectory map of every traced subtask (needs the scenes)
};

struct ReportOutput {
  std::string index;                  // DIR/index.html
  size_t runs = 0;
  size_t pages = 0;                   // subtask pages written
  size_t images = 0;                  // pictures copied or drawn
  std::vector<std::string> warnings;  // one line each: what a run lacks
};

// Throws stegnav::Error (one line) when a folder is not a run or `out_dir`
// cannot be written; a run without traces, trace images, split or scenes
// only gets notes on its pages (and warnings).
ReportOutput write_report(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                          const ReportOptions& options = {});

}  // namespace stegnav::results
