#pragma once
// A run folder as `stegnav report` reads it (report_site.hpp): the tables'
// view (manifest, recomputed summary), the result lines of the done
// episodes, the traces (traces/<scene>__<episode>.json) and, from the split
// the manifest names, each subtask's query. Only reads; what is missing
// (no traces/, no trace images, a split or scene that is not found) becomes
// a note the pages show, never an error. A folder that is not a run is one.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/results/subtask_result.hpp"
#include "stegnav/results/tables.hpp"

namespace stegnav::results {

// What the agent was asked, from the split's episode file.
struct ReportQuery {
  std::string question;         // the text the agent got ("Can you find the ...?"); "" when unknown
  std::string description;      // description goals: the instance's lang_desc
  std::string reference_image;  // image goals: the reference image's file (a path); "" otherwise
  std::string note;             // why the query is incomplete; "" when it is not
};

struct ReportSubtask {
  SubtaskResult result;                 // its subtasks.jsonl line
  std::string trace_stem;               // "<scene file stem>__<episode>", as the batch runner names traces
  std::string page;                     // its page's file name in the run's site folder
  ReportQuery query;
};

struct ReportRun {
  std::string folder;              // as given
  std::string name;                // its folder in the site (unique among the runs)
  TableRun table;                  // manifest, summary, label
  std::vector<ReportSubtask> subtasks;          // subtasks.jsonl order (done episodes only)
  std::map<std::string, nlohmann::json> traces; // trace stem -> that episode's "subtasks" array
  bool has_traces = false;         // traces/ exists
  bool has_trace_images = false;   // traces/images/ exists (eval --trace-images)
  std::vector<std::string> notes;  // what is missing, one sentence each

  // The subtask's entry of its trace's "subtasks" array; null without one.
  const nlohmann::json* trace_entry(const ReportSubtask& subtask) const;
};

// The stem the batch runner gives an episode's trace: the scene file's stem,
// "__", the episode id; '/' and ' ' as '_'.
std::string report_trace_stem(const std::string& scene_id, const std::string& episode_id);

// Reads one run. Throws stegnav::Error naming the folder when it is missing
// or not a run (no manifest.json), or when its manifest or lines are bad.
// `name` is its folder in the site.
ReportRun load_report_run(const std::string& run_dir, const std::string& name);

}  // namespace stegnav::results
