#pragma once
// index.html of `stegnav report`: the paper's tables across the runs, then
// one section a run (manifest, SR/SPL overall and per modality, the error
// categories as a bar chart, notes on what the run lacks) with a table of
// every subtask that sorts on a header click and filters by modality,
// success and error category (report_assets.hpp has the script).
#include <string>
#include <vector>

#include "stegnav/results/report_run.hpp"
#include "stegnav/results/table_format.hpp"

namespace stegnav::results {

// The value a subtask row carries in data-error (and the error filter
// offers): "none" for a success, "unclassified" for a failure without a
// category, else to_string(category).
std::string report_error_key(const SubtaskResult& result);

// The filter controls and the table of one run's subtasks, one <tr> a
// subtask with data-modality, data-success (yes/no), data-error,
// data-scene, data-episode and data-index; the first cell links to its page.
std::string subtask_table_html(const ReportRun& run);

// One run's section of the index.
std::string run_section_html(const ReportRun& run);

// What the index shows across runs.
struct ReportOverview {
  std::vector<Table> tables;         // main results, objectnav, errors (those with runs)
  std::vector<std::string> figures;  // PNG paths relative to the site ("tables/errors.png")
  std::string tables_folder;         // where the CSV/Markdown/LaTeX are, relative to the site
};

std::string index_html(const std::vector<ReportRun>& runs, const ReportOverview& overview);

}  // namespace stegnav::results
