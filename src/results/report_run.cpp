#include "stegnav/results/report_run.hpp"

#include <filesystem>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/query.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/dataset/goat_io.hpp"
#include "stegnav/dataset/split_layout.hpp"
#include "stegnav/results/report_html.hpp"
#include "stegnav/results/result_reader.hpp"

namespace stegnav::results {
namespace {

namespace fs = std::filesystem;

// the episodes of the run's split, by (scene id, episode id)
struct SplitIndex {
  std::vector<dataset::GoatFile> files;
  std::vector<std::string> folders;  // each file's folder (image goals are relative to it)
  std::map<std::pair<std::string, std::string>, std::pair<size_t, size_t>> episodes;  // -> (file, episode)
};

SplitIndex read_split(const std::string& episodes_dir) {
  SplitIndex split;
  for (const std::string& path : dataset::episode_files(episodes_dir)) {
    split.files.push_back(dataset::read_goat_file(path));
    split.folders.push_back(fs::path(path).parent_path().string());
    const dataset::GoatFile& file = split.files.back();
    for (size_t e = 0; e < file.episodes.size(); ++e) {
      split.episodes[{file.episodes[e].scene_id, file.episodes[e].episode_id.str()}] = {split.files.size() - 1, e};
    }
  }
  return split;
}

ReportQuery query_of(const SplitIndex& split, const SubtaskResult& result) {
  ReportQuery query;
  const auto found = split.episodes.find({result.record.scene_id, result.record.episode_id.str()});
  if (found == split.episodes.end()) {
    query.note = "the split has no such episode";
    return query;
  }
  const dataset::GoatFile& file = split.files[found->second.first];
  const dataset::GoatEpisode& episode = file.episodes[found->second.second];
  const size_t task = static_cast<size_t>(result.record.subtask_index);
  if (task >= episode.tasks.size()) {
    query.note = "the split's episode has no such subtask";
    return query;
  }
  try {
    const dataset::Subtask& subtask = episode.tasks[task];
    Query asked;
    asked.category = subtask.object_category;
    asked.modality = static_cast<QueryModality>(static_cast<int>(subtask.modality));
    if (subtask.modality != dataset::Modality::object) {
      const dataset::GoalInstance& goal = *dataset::accepted_instances(file, episode, task).front();
      if (subtask.modality == dataset::Modality::description) {
        asked.description = goal.lang_desc;
        query.description = goal.lang_desc;
      } else {
        const std::string& image = goal.image_goals.at(static_cast<size_t>(subtask.image_index)).image_path;
        if (!image.empty()) query.reference_image = split.folders[found->second.first] + "/" + image;
        if (query.reference_image.empty() || !fs::is_regular_file(query.reference_image)) {
          query.note = cat("the reference image ", image.empty() ? "(none named)" : query.reference_image,
                           " is not found");
          query.reference_image.clear();
        }
      }
    }
    query.question = asked.question();
  } catch (const Error& e) {
    query.note = e.what();
  } catch (const std::out_of_range& e) {
    query.note = cat("image goal out of range: ", e.what());
  }
  return query;
}

std::string page_name(const ReportSubtask& s, std::set<std::string>* used) {
  const std::string base = safe_file_name(cat(s.trace_stem, "_", s.result.record.subtask_index));
  std::string name = base + ".html";
  for (int n = 2; !used->insert(name).second; ++n) name = cat(base, "-", n, ".html");
  return name;
}

}  // namespace

std::string report_trace_stem(const std::string& scene_id, const std::string& episode_id) {
  std::string name = fs::path(dataset::scene_file_of(scene_id)).stem().string() + "__" + episode_id;
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  return name;
}

const nlohmann::json* ReportRun::trace_entry(const ReportSubtask& subtask) const {
  const auto found = traces.find(subtask.trace_stem);
  if (found == traces.end() || !found->second.is_array()) return nullptr;
  for (const nlohmann::json& entry : found->second) {
    if (entry.is_object() && entry.value("index", -1) == subtask.result.record.subtask_index) return &entry;
  }
  return nullptr;
}

ReportRun load_report_run(const std::string& run_dir, const std::string& name) {
  if (!fs::is_directory(run_dir)) throw Error(cat(run_dir, ": no such run folder"));
  if (!fs::is_regular_file(fs::path(run_dir) / kManifestFile)) {
    throw Error(cat(run_dir, ": not a run folder (no ", kManifestFile, ")"));
  }
  ReportRun run;
  run.folder = run_dir;
  run.name = name;
  run.table = load_table_run(run_dir);
  const RunResults results = read_run_results(run_dir);
  const fs::path traces = fs::path(run_dir) / "traces";
  run.has_traces = fs::is_directory(traces);
  run.has_trace_images = fs::is_directory(traces / "images");
  if (!run.has_traces) {
    run.notes.push_back("This run has no traces/ folder (eval --no-traces): the subtask pages show its result lines "
                        "only, without decisions, prompts or maps.");
  } else if (!run.has_trace_images) {
    run.notes.push_back("This run kept no prompt images (eval without --trace-images): the prompts are shown "
                        "without the images the VLM saw.");
  }

  std::optional<SplitIndex> split;
  try {
    split = read_split(run.table.manifest.episodes_dir);
  } catch (const Error& e) {
    run.notes.push_back(cat("The split is not readable, so queries show the category only: ", e.what()));
  }
  std::set<std::string> missing_traces, pages;
  for (const SubtaskResult& result : results.subtasks) {
    ReportSubtask s;
    s.result = result;
    s.trace_stem = report_trace_stem(result.record.scene_id, result.record.episode_id.str());
    s.page = page_name(s, &pages);
    if (split) s.query = query_of(*split, result);
    if (s.query.question.empty()) {
      s.query.question = cat("Can you find the ", result.category, "?");
      if (s.query.note.empty()) s.query.note = "the split was not read";
    }
    if (run.has_traces && !run.traces.count(s.trace_stem) && !missing_traces.count(s.trace_stem)) {
      const fs::path path = traces / (s.trace_stem + ".json");
      try {
        if (!fs::is_regular_file(path)) throw Error(cat(path.string(), ": not found"));
        const nlohmann::json trace = read_json_file(path.string());
        run.traces[s.trace_stem] = trace.at("subtasks");
      } catch (const std::exception& e) {
        missing_traces.insert(s.trace_stem);
        run.notes.push_back(cat("No trace for episode ", result.record.episode_id.str(), " of ",
                                result.record.scene_id, ": ", e.what()));
      }
    }
    run.subtasks.push_back(std::move(s));
  }
  return run;
}

}  // namespace stegnav::results
