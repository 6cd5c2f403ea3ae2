#pragma once
// The ground-truth trajectory maps of `stegnav report`'s subtask pages,
// drawn with trajectory_map.hpp over each run's scenes (found under its
// manifest's scenes_dir; each scene is loaded once for all runs).
#include <map>
#include <string>

#include "stegnav/results/report_files.hpp"
#include "stegnav/results/report_run.hpp"
#include "stegnav/results/report_subtask.hpp"
#include "stegnav/results/trajectory_map.hpp"

namespace stegnav::results {

class ReportMapDrawer {
 public:
  // Draws the map of run.subtasks[position] into images/<page>_trajectory.png;
  // a missing trace or scene gives a note instead.
  SubtaskPictures draw(const ReportRun& run, size_t position, ReportImages* images);

 private:
  std::map<std::string, MapScene> scenes_;        // by mesh path and grid settings
  std::map<std::string, std::string> failures_;   // the same key -> why it could not be loaded
};

}  // namespace stegnav::results
