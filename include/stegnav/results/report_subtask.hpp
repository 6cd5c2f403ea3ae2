#pragma once
// One subtask's page of `stegnav report`: its result line, the query (text,
// or the reference image of an image goal), the bird's-eye maps (the
// ground-truth trajectory map and the agent's own map), and every
// high-level decision in order: goal, outcome, the ground-truth identity of
// the chosen node, the path walked, and each VLM call (prompt text, the
// images shown, the replies, the parsed decision, whether it fell back).
#include <string>

#include "stegnav/results/report_files.hpp"
#include "stegnav/results/report_run.hpp"

namespace stegnav::results {

// The ground-truth trajectory map the site drew for the page, if any.
struct SubtaskPictures {
  std::string trajectory_map;   // href relative to the run's folder; "" without one
  std::string trajectory_note;  // why there is none ("" when there is one)
};

// The page of run.subtasks[position], to be written as <run folder>/<page>;
// the agent's map, the reference image and the prompt images are copied
// through `images` as they are met.
std::string subtask_page_html(const ReportRun& run, size_t position, const SubtaskPictures& pictures,
                              ReportImages* images);

}  // namespace stegnav::results
