#pragma once
// The paper's tables and figures regenerated from run folders (result files
// only: manifest.json and the result lines; summary.json is recomputed):
//   main_results   Table 1: SR and SPL overall and per modality, per run
//   objectnav      Table 2: SR and SPL of objectnav-protocol runs
//   ablation       Table 3: the sweep's configs none .. full with their components
//   ablation_targets, ablation_paired  (not in the paper) the sweep split by
//                  target history, and its steps compared subtask by subtask
//   errors         the error-analysis figure as a table: failures per category
// each as CSV, Markdown and LaTeX; plus errors.png and sr_spl.png. The
// paper's own figures appear as rows (or columns) labelled "paper (reported)".
#include <string>
#include <vector>

#include "stegnav/results/manifest.hpp"
#include "stegnav/results/run_summary.hpp"
#include "stegnav/results/subtask_result.hpp"
#include "stegnav/results/table_format.hpp"

namespace stegnav::results {

// A run folder as the tables see it.
struct TableRun {
  std::string folder;  // as given
  std::string label;   // "agent (ablation)" from the manifest, else the folder's name
  Manifest manifest;
  RunSummary summary;  // recomputed from the done episodes' lines
  std::vector<SubtaskResult> subtasks;  // the done episodes' subtask lines (for paired comparisons)
  std::vector<EpisodeResult> episodes;  // the done episodes' lines
};

// The run's summary with every subtask scored again under `protocol`: the
// lines record the stop distance, so any protocol scores any run (a subtask
// that crashed stays failed).
RunSummary summary_under(const TableRun& run, const dataset::SuccessProtocol& protocol);

// Throws stegnav::Error naming the folder when its manifest or lines are bad.
TableRun load_table_run(const std::string& run_dir);
// Makes duplicate labels unique by appending " [folder name]".
void disambiguate_labels(std::vector<TableRun>* runs);

Table main_results_table(const std::vector<TableRun>& runs);
// Each GOAT run's SR and SPL under both success protocols, side by side from
// the same lines: the paper's (1.0 m) and GOAT-Bench's official (0.25 m),
// overall and per modality.
Table success_protocols_table(const std::vector<TableRun>& runs);
Table objectnav_table(const std::vector<TableRun>& runs);
// `sweep_runs` in any order with their sweep config names as manifest.ablation
// or folder names; rows come out in sweep_configs() order.
Table ablation_table(const std::vector<TableRun>& sweep_runs);
// Not in the paper: each step of the sweep (none to sg, ..., sg+qig+ofg to
// full, and none to full) compared subtask by subtask per modality and
// target history: gained, lost, McNemar's exact p, the SR and SPL
// differences and the SPL difference's 95 % bootstrap interval.
Table ablation_paired_table(const std::vector<TableRun>& sweep_runs);
Table error_table(const std::vector<TableRun>& runs);

struct TablesOutput {
  std::vector<std::string> files;  // everything written, paths under the out folder
  std::string markdown;            // every table's Markdown, for printing
};

// Loads the runs (and the sweep's, when `sweep_dir` is not empty), writes the
// tables that have rows into `out_dir` (created), plus the figures.
TablesOutput write_tables(const std::vector<std::string>& run_dirs, const std::string& sweep_dir,
                          const std::string& out_dir);

}  // namespace stegnav::results
