#include "stegnav/results/report_subtask.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/results/report_html.hpp"
#include "stegnav/results/report_index.hpp"

namespace stegnav::results {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// a field as text whatever its type; "" when missing or null
std::string text_of(const json& j, const char* key) {
  const auto found = j.find(key);
  if (found == j.end() || found->is_null()) return "";
  return found->is_string() ? found->get<std::string>() : found->dump();
}

std::string point_text(const json& p) {
  if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number()) return p.dump();
  return "(" + fixed_text(p[0].get<double>(), 2) + ", " + fixed_text(p[1].get<double>(), 2) + ", " + fixed_text(p[2].get<double>(), 2) +
         ")";
}

std::string fact_html(const std::string& name, const std::string& value_html) {
  return "<dt>" + escape_html(name) + "</dt><dd>" + value_html + "</dd>\n";
}

std::string outcome_html(const SubtaskResult& r) {
  if (r.success) return "<span class=\"ok\">success</span>";
  const std::string key = report_error_key(r);
  const auto category = parse_error_category(key);
  return "<span class=\"bad\">failed: " +
         escape_html(category ? std::string(display_name(*category)) : std::string("unclassified")) + "</span>" +
         (r.crashed ? " <span class=\"badge bad\">crashed</span>" : "");
}

std::string result_html(const SubtaskResult& r, const json* trace) {
  std::string html = "<dl class=\"facts\">\n";
  html += fact_html("outcome", outcome_html(r));
  if (!r.failure_reason.empty()) html += fact_html("why", escape_html(r.failure_reason));
  if (trace) html += fact_html("stop reason", escape_html(text_of(*trace, "stop_reason")));
  html += fact_html("called stop", r.record.called_stop ? "yes" : "no");
  html += fact_html("SPL", fixed_text(r.spl, 3));
  html += fact_html("start to goal (geodesic)", fixed_text(r.record.d0_m, 2) + " m");
  html += fact_html("path walked", fixed_text(r.record.path_length_m, 2) + " m");
  html += fact_html("stop to goal (geodesic)", std::isfinite(r.record.stop_distance_m)
                                              ? fixed_text(r.record.stop_distance_m, 2) + " m"
                                              : std::string("unreachable"));
  html += fact_html("actions, high-level steps", cat(r.record.steps, ", ", r.high_level_steps));
  html += fact_html("VLM", escape_html(cat(r.vlm_calls, " calls, ", r.tokens(), " tokens, ", r.vlm_retries, " retries, ",
                                      r.vlm_fallbacks, " fallbacks")));
  if (trace && trace->contains("targets")) html += fact_html("target instances", escape_html(trace->at("targets").dump()));
  html += fact_html("time", fixed_text(r.wall_seconds, 2) + " s");
  return html + "</dl>\n";
}

std::string query_html(const ReportSubtask& s, ReportImages* images) {
  std::string html = "<p class=\"query\">" + escape_html(s.query.question) + "</p>\n";
  if (!s.query.reference_image.empty()) {
    const std::string name =
        "query_" + s.page.substr(0, s.page.size() - 5) + fs::path(s.query.reference_image).extension().string();
    const std::string href = images->copy(s.query.reference_image, name);
    if (!href.empty()) {
      html += "<figure><img class=\"query-image\" src=\"" + escape_html(href) +
              "\" alt=\"the reference image\"><figcaption>the reference image (" +
              escape_html(fs::path(s.query.reference_image).filename().string()) + ")</figcaption></figure>\n";
    }
  }
  if (!s.query.note.empty()) html += "<p class=\"note\">" + escape_html("Query incomplete: " + s.query.note) + "</p>\n";
  return html;
}

std::string maps_html(const ReportRun& run, const ReportSubtask& s, const SubtaskPictures& pictures,
                      ReportImages* images) {
  std::string html = "<div class=\"maps\">\n";
  if (!pictures.trajectory_map.empty()) {
    html += "<figure><img src=\"" + escape_html(pictures.trajectory_map) +
            "\" alt=\"trajectory map\"><figcaption>Bird's-eye trajectory map over the scene's ground truth: path "
            "(blue) from the start (green), chosen frontiers (orange dots) and objects (purple squares, filled: a "
            "target instance), numbered in decision order, targets (red crosses), stop (black ring).</figcaption>"
            "</figure>\n";
  } else {
    html += "<p class=\"note\">" + escape_html("No trajectory map: " + pictures.trajectory_note) + "</p>\n";
  }
  const std::string map_name = cat(s.trace_stem, "_map", s.result.record.subtask_index, ".png");
  const std::string href = run.has_traces ? images->copy(run.folder + "/traces/" + map_name, map_name) : "";
  if (!href.empty()) {
    html += "<figure><img src=\"" + escape_html(href) +
            "\" alt=\"the agent's map\"><figcaption>The agent's own map at the end of the subtask (occupancy, "
            "frontiers, scene-graph nodes, trajectory, target): traces/" +
            escape_html(map_name) + "</figcaption></figure>\n";
  } else if (run.has_traces) {
    html += "<p class=\"note\">" + escape_html("No agent map (traces/" + map_name + " is not in the run).") + "</p>\n";
  }
  return html + "</div>\n";
}

std::string ground_truth_html(const json& d) {
  if (!d.contains("ground_truth_instance")) {
    const std::string kind = d.value("goal_kind", "");
    if (kind == "object") return "not recorded";
    if (kind == "frontier" || kind == "explore") return escape_html("none: a " + kind + " goal is no instance");
    return escape_html("not recorded: the evaluation identifies object goals only (this is a " + kind + " goal)");
  }
  const json& instance = d.at("ground_truth_instance");
  if (instance.is_null()) return "<span class=\"bad\">no ground-truth instance at the chosen node</span>";
  const bool target = d.value("is_target", false);
  return escape_html(cat("instance ", instance.dump(), " (", text_of(d, "ground_truth_category"), ")")) +
         (target ? " <span class=\"badge ok\">a target</span>" : " <span class=\"badge bad\">not a target</span>");
}

std::string path_html(const json& d) {
  const auto found = d.find("path");
  if (found == d.end() || !found->is_array() || found->empty()) return "no steps walked";
  const json& path = *found;
  std::string html = escape_html(cat(path.size(), " positions, ", point_text(path.front()), " to ",
                                     point_text(path.back())));
  html += "<details><summary>every position</summary><pre>";
  for (const json& p : path) html += escape_html(point_text(p)) + "\n";
  return html + "</pre></details>";
}

std::string call_html(const ReportRun& run, const json& call, size_t number, ReportImages* images) {
  std::string html = "<div class=\"call\">\n<h4>VLM call " + std::to_string(number) + ": " +
                     escape_html(text_of(call, "kind")) + "</h4>\n";
  html += "<p>parsed: <code>" + escape_html(text_of(call, "parsed")) + "</code>";
  if (call.value("fell_back", false)) html += " <span class=\"badge bad\">fell back: the reply did not parse</span>";
  html += "</p>\n";
  const std::string prompt = text_of(call, "prompt");
  html += "<details><summary>prompt (" + std::to_string(prompt.size()) + " characters)</summary><pre class=\"prompt\">" +
          escape_html(prompt) + "</pre></details>\n";
  const int shown = call.value("images", 0);
  const auto files = call.find("image_files");
  if (files != call.end() && files->is_array() && !files->empty()) {
    html += "<div class=\"thumbs\">\n";
    for (size_t i = 0; i < files->size(); ++i) {
      if (!(*files)[i].is_string()) continue;
      const std::string file = (*files)[i].get<std::string>();
      const std::string href = images->copy(run.folder + "/traces/" + file, fs::path(file).filename().string());
      if (href.empty()) {
        html += "<p class=\"note\">" + escape_html(cat("[image ", i + 1, "] traces/", file, " is missing")) + "</p>\n";
        continue;
      }
      html += "<figure><a href=\"" + escape_html(href) + "\"><img src=\"" + escape_html(href) + "\" alt=\"" +
              escape_html(cat("image ", i + 1)) + "\"></a><figcaption>[image " + std::to_string(i + 1) +
              "]</figcaption></figure>\n";
    }
    html += "</div>\n";
  } else if (shown > 0) {
    html += "<p class=\"muted\">" + escape_html(cat(shown, " images shown to the VLM, not kept (eval --trace-images)")) +
            "</p>\n";
  }
  const auto replies = call.find("replies");
  if (replies != call.end() && replies->is_array()) {
    for (size_t i = 0; i < replies->size(); ++i) {
      const json& reply = (*replies)[i];
      html += "<p class=\"muted\">" + std::string(i == 0 ? "reply" : "reply to the re-ask") + ":</p><pre class=\"reply\">" +
              escape_html(reply.is_string() ? reply.get<std::string>() : reply.dump()) + "</pre>\n";
    }
  }
  return html + "</div>\n";
}

std::string decision_html(const ReportRun& run, const json& d, size_t number, ReportImages* images) {
  std::string kind = "decision";
  if (d.contains("is_target")) kind += d.value("is_target", false) ? " chosen-target" : " chosen-other";
  std::string html = "<section class=\"" + kind + "\" id=\"decision-" + std::to_string(number) + "\">\n";
  html += "<h3>Decision " + std::to_string(number) + ": " + escape_html(text_of(d, "goal")) + " <span class=\"badge\">" +
          escape_html(text_of(d, "goal_kind")) + "</span> <span class=\"badge\">" + escape_html(text_of(d, "outcome")) +
          "</span></h3>\n<dl class=\"facts\">\n";
  if (!text_of(d, "goal_category").empty()) html += fact_html("chosen node's label", escape_html(text_of(d, "goal_category")));
  if (d.contains("goal_position")) html += fact_html("goal position", escape_html(point_text(d.at("goal_position"))));
  html += fact_html("ground truth", ground_truth_html(d));
  html += fact_html("walked", escape_html(cat(fixed_text(d.value("travelled_m", 0.0), 2), " m in ", d.value("actions", 0),
                                         " actions")));
  html += fact_html("path", path_html(d));
  html += "</dl>\n";
  const auto prompts = d.find("prompts");
  if (prompts != d.end() && prompts->is_array()) {
    for (size_t i = 0; i < prompts->size(); ++i) html += call_html(run, (*prompts)[i], i + 1, images);
    if (prompts->empty()) html += "<p class=\"muted\">no VLM call at this step</p>\n";
  }
  return html + "</section>\n";
}

// one line a decision, linking to its section: the whole subtask at a glance
std::string glance_html(const json& decisions) {
  std::string html = "<table class=\"glance\">\n<thead><tr><th>#</th><th>goal</th><th>kind</th><th>outcome</th>"
                     "<th>ground truth</th><th>walked (m)</th><th>VLM calls</th></tr></thead>\n<tbody>\n";
  for (size_t i = 0; i < decisions.size(); ++i) {
    const json& d = decisions[i];
    const auto prompts = d.find("prompts");
    const size_t calls = prompts != d.end() && prompts->is_array() ? prompts->size() : 0;
    html += "<tr><td><a href=\"#decision-" + std::to_string(i + 1) + "\">" + std::to_string(i + 1) + "</a></td><td>" +
            escape_html(text_of(d, "goal")) + "</td><td>" + escape_html(text_of(d, "goal_kind")) + "</td><td>" +
            escape_html(text_of(d, "outcome")) + "</td><td>" + ground_truth_html(d) + "</td><td class=\"num\">" +
            fixed_text(d.value("travelled_m", 0.0), 2) + "</td><td class=\"num\">" + std::to_string(calls) + "</td></tr>\n";
  }
  return html + "</tbody>\n</table>\n";
}

std::string crumbs_html(const ReportRun& run, size_t position) {
  std::string html = "<nav class=\"crumbs\"><a href=\"../index.html#run-" + escape_html(safe_file_name(run.name)) +
                     "\">&larr; index</a>";
  if (position > 0) html += "<a href=\"" + escape_html(run.subtasks[position - 1].page) + "\">previous subtask</a>";
  if (position + 1 < run.subtasks.size()) {
    html += "<a href=\"" + escape_html(run.subtasks[position + 1].page) + "\">next subtask</a>";
  }
  return html + "</nav>\n";
}

}  // namespace

std::string subtask_page_html(const ReportRun& run, size_t position, const SubtaskPictures& pictures,
                              ReportImages* images) {
  const ReportSubtask& s = run.subtasks.at(position);
  const SubtaskResult& r = s.result;
  const std::string title = cat(dataset::scene_file_of(r.record.scene_id), " episode ", r.record.episode_id.str(),
                                " subtask ", r.record.subtask_index, ": ", dataset::to_string(r.record.modality), " ",
                                r.category);
  const json* trace = run.trace_entry(s);
  std::string html = page_begin(title + " - " + run.name, "../");
  html += crumbs_html(run, position);
  html += "<h1>" + escape_html(title) + "</h1>\n<p class=\"muted\">" + escape_html(run.table.label + ", " + run.folder) +
          "</p>\n";
  html += result_html(r, trace);
  html += "<h2>Query</h2>\n" + query_html(s, images);
  html += "<h2>Maps</h2>\n" + maps_html(run, s, pictures, images);
  html += "<h2>Decisions</h2>\n";
  if (trace == nullptr) {
    html += "<p class=\"note\">" +
            escape_html(run.has_traces ? "The run's traces have no entry for this subtask."
                                       : "This run has no traces/ folder: its decisions were not recorded.") +
            "</p>\n";
  } else {
    const auto decisions = trace->find("decisions");
    if (decisions == trace->end() || !decisions->is_array() || decisions->empty()) {
      html += "<p class=\"muted\">no high-level decision</p>\n";
    } else {
      html += "<p class=\"muted\">" + std::to_string(decisions->size()) + " high-level decisions, in order.</p>\n";
      html += glance_html(*decisions);
      for (size_t i = 0; i < decisions->size(); ++i) html += decision_html(run, (*decisions)[i], i + 1, images);
    }
  }
  return html + page_end("../");
}

}  // namespace stegnav::results
