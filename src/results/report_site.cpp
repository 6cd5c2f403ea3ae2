#include "stegnav/results/report_site.hpp"

#include <filesystem>
#include <set>

#include "stegnav/core/error.hpp"
#include "stegnav/results/report_assets.hpp"
#include "stegnav/results/result_reader.hpp"
#include "stegnav/results/report_files.hpp"
#include "stegnav/results/report_html.hpp"
#include "stegnav/results/report_index.hpp"
#include "stegnav/results/report_maps.hpp"
#include "stegnav/results/report_run.hpp"
#include "stegnav/results/report_subtask.hpp"
#include "stegnav/results/tables.hpp"

namespace stegnav::results {
namespace {

namespace fs = std::filesystem;

constexpr const char* kTablesFolder = "tables";

std::string site_folder_name(const std::string& folder) {
  const std::string name = safe_file_name(run_folder_name(folder));
  // names the site itself uses are taken by its own files
  return name == "assets" || name == kTablesFolder || name == "index.html" ? name + "_run" : name;
}

// the paper's tables of the runs, as write_tables lays them out
ReportOverview overview_of(const std::vector<ReportRun>& runs) {
  std::vector<TableRun> goat, objectnav;
  for (const ReportRun& run : runs) (run.table.manifest.protocol == "objectnav" ? objectnav : goat).push_back(run.table);
  ReportOverview overview;
  overview.tables_folder = kTablesFolder;
  if (!goat.empty()) overview.tables.push_back(main_results_table(goat));
  if (!objectnav.empty()) overview.tables.push_back(objectnav_table(objectnav));
  if (!goat.empty()) {
    overview.tables.push_back(error_table(goat));
    overview.figures.push_back(cat(kTablesFolder, "/errors.png"));
    overview.figures.push_back(cat(kTablesFolder, "/sr_spl.png"));
  }
  return overview;
}

void make_folder(const std::string& folder) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  if (ec || !fs::is_directory(folder)) {
    throw Error(cat(folder, ": cannot create: ", ec ? ec.message() : "not a folder"));
  }
}

}  // namespace

ReportOutput write_report(const std::vector<std::string>& run_dirs, const std::string& out_dir,
                          const ReportOptions& options) {
  if (run_dirs.empty()) throw Error("report: no run folders given");
  std::vector<ReportRun> runs;
  std::set<std::string> names;
  for (const std::string& dir : run_dirs) {
    std::string name = site_folder_name(dir);
    for (int n = 2; !names.insert(name).second; ++n) name = cat(site_folder_name(dir), "_", n);
    runs.push_back(load_report_run(dir, name));
  }
  {
    std::vector<TableRun> tables;
    for (const ReportRun& run : runs) tables.push_back(run.table);
    disambiguate_labels(&tables);
    for (size_t i = 0; i < runs.size(); ++i) runs[i].table.label = tables[i].label;
  }

  make_folder(out_dir);
  write_report_assets(out_dir);  // the first file written: an unwritable folder fails here
  write_tables(run_dirs, "", out_dir + "/" + kTablesFolder);

  ReportOutput output;
  output.runs = runs.size();
  ReportMapDrawer maps;
  for (const ReportRun& run : runs) {
    const std::string folder = out_dir + "/" + run.name;
    make_folder(folder);
    ReportImages images(folder);
    std::set<std::string> map_problems;
    size_t drawn = 0;
    for (size_t i = 0; i < run.subtasks.size(); ++i) {
      SubtaskPictures pictures;
      if (options.trajectory_maps) {
        pictures = maps.draw(run, i, &images);
      } else {
        pictures.trajectory_note = "not drawn (stegnav report --no-maps)";
      }
      if (pictures.trajectory_map.empty()) {
        map_problems.insert(pictures.trajectory_note);
      } else {
        ++drawn;
      }
      write_report_file(folder + "/" + run.subtasks[i].page, subtask_page_html(run, i, pictures, &images));
      ++output.pages;
    }
    output.images += images.copied() + drawn;
    for (const std::string& note : run.notes) output.warnings.push_back(cat(run.folder, ": ", note));
    if (options.trajectory_maps && !map_problems.empty()) {
      std::string text;
      for (const std::string& problem : map_problems) text += (text.empty() ? "" : "; ") + problem;
      output.warnings.push_back(cat(run.folder, ": ", run.subtasks.size() - drawn, " of ", run.subtasks.size(),
                                    " trajectory maps not drawn: ", text));
    }
  }
  output.index = out_dir + "/index.html";
  write_report_file(output.index, index_html(runs, overview_of(runs)));
  return output;
}

}  // namespace stegnav::results
