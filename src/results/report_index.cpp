#include "stegnav/results/report_index.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/dataset/goat_episode.hpp"
#include "stegnav/results/report_html.hpp"

namespace stegnav::results {
namespace {

std::string modality_label(dataset::Modality m) {
  switch (m) {
    case dataset::Modality::object: return "Object";
    case dataset::Modality::description: return "Language (description)";
    case dataset::Modality::image: return "Image";
  }
  return "?";
}

std::string error_label(const std::string& key) {
  if (key == "none") return "none (success)";
  if (key == "unclassified") return "Unclassified failure";
  const auto category = parse_error_category(key);
  return category ? std::string(display_name(*category)) : key;
}

std::string fact(const std::string& name, const std::string& value) {
  return "<dt>" + escape_html(name) + "</dt><dd>" + escape_html(value.empty() ? "--" : value) + "</dd>\n";
}

std::string join(const std::vector<std::string>& parts, const std::string& separator) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

std::string manifest_html(const ReportRun& run) {
  const Manifest& m = run.table.manifest;
  const dataset::SuccessProtocol& p = run.table.summary.metrics.protocol;
  std::vector<std::string> seeds;
  for (const auto& [name, seed] : m.seeds) seeds.push_back(cat(name, " ", seed));
  std::string html = "<dl class=\"facts\">\n";
  html += fact("run folder", run.folder);
  html += fact("agent", m.agent + (m.ablation.empty() ? "" : " (ablation " + m.ablation + ")"));
  html += fact("profile", m.profile);
  html += fact("protocol", cat(p.name, ": success within ", fixed_text(p.success_distance_m, 2), " m, ", p.max_steps,
                               " actions a subtask"));
  html += fact("VLM backend", m.vlm_backend + (m.vlm_model.empty() ? "" : ", model " + m.vlm_model));
  html += fact("seeds", join(seeds, ", "));
  html += fact("scenes", m.scenes_dir);
  html += fact("split", m.episodes_dir);
  html += fact("shard", to_string(m.shard) + (m.merged_from.empty() ? "" : cat(" (merged from ", m.merged_from.size(),
                                                                              " shards)")));
  const bool has_revision = m.git_revision.empty() || m.version.find(m.git_revision) != std::string::npos;
  html += fact("binary", m.version + (has_revision ? "" : " (git " + m.git_revision + ")"));
  html += fact("host, start", m.host + ", " + m.start_time +
                                  (m.resumes.empty() ? "" : cat(" (resumed ", m.resumes.size(), " times)")));
  html += fact("command line", join(m.command_line, " "));
  html += "</dl>\n<details><summary>the whole config (manifest.json: config)</summary>\n<pre>" +
          escape_html(m.config.dump(2)) + "</pre></details>\n";
  return html;
}

std::string score_row(const std::string& label, const dataset::MeanScores& mean) {
  const auto pct = [&](double v) { return mean.count ? fixed_text(100.0 * v, 1) : std::string("--"); };
  return "<tr><th scope=\"row\">" + escape_html(label) + "</th><td class=\"num\">" + std::to_string(mean.count) +
         "</td><td class=\"num\">" + pct(mean.success_rate) + "</td><td class=\"num\">" + pct(mean.spl) +
         "</td></tr>\n";
}

std::string scores_html(const ReportRun& run) {
  const RunSummary& s = run.table.summary;
  std::string html = "<table class=\"scores\" data-run=\"" + escape_html(run.name) +
                     "\">\n<thead><tr><th></th><th>subtasks</th><th>SR (%)</th><th>SPL (%)</th></tr></thead>\n<tbody>\n";
  html += score_row("Overall", s.metrics.subtask_mean);
  for (dataset::Modality m : dataset::kModalities) {
    const auto found = s.metrics.per_modality.find(m);
    html += score_row(modality_label(m), found == s.metrics.per_modality.end() ? dataset::MeanScores{} : found->second);
  }
  html += score_row(cat("Episode mean (", s.metrics.episodes, " episodes)"), s.metrics.episode_mean);
  html += "</tbody>\n</table>\n";
  html += "<p class=\"muted\">" +
          escape_html(cat(s.actions, " actions, ", s.high_level_steps, " high-level steps, ", s.vlm.calls,
                          " VLM calls (", s.vlm.prompt_tokens + s.vlm.completion_tokens, " tokens, ", s.vlm.fallbacks,
                          " fallbacks), ", s.crashed_subtasks, " crashed subtasks")) +
          "</p>\n";
  return html;
}

std::string error_chart_html(const ReportRun& run) {
  const RunSummary& s = run.table.summary;
  std::vector<std::pair<std::string, size_t>> bars;
  for (ErrorCategory c : kErrorCategories) bars.push_back({std::string(display_name(c)), s.failures_by_category.at(c)});
  if (s.failures_by_category.at(ErrorCategory::none) > 0) {
    bars.push_back({"Unclassified", s.failures_by_category.at(ErrorCategory::none)});
  }
  size_t most = 1;
  for (const auto& bar : bars) most = std::max(most, bar.second);
  std::string html = "<div class=\"chart\" role=\"img\" aria-label=\"failed subtasks by error category\">\n";
  for (const auto& [label, count] : bars) {
    const double width = 100.0 * static_cast<double>(count) / static_cast<double>(most);
    html += "<div class=\"bar-row\"><span>" + escape_html(label) + "</span><div><div class=\"bar" +
            (count == 0 ? " zero" : "") + "\" style=\"width:" + fixed_text(width, 1) + "%\"></div></div><span class=\"count\">" +
            std::to_string(count) + "</span></div>\n";
  }
  html += "</div>\n<p class=\"muted\">" + escape_html(cat(s.failures, " failed subtasks of ",
                                                           s.metrics.subtask_mean.count, ".")) + "</p>\n";
  return html;
}

std::string select_html(const std::string& key, const std::string& label,
                        const std::vector<std::pair<std::string, std::string>>& options) {
  std::string html = "<label>" + escape_html(label) + "<select data-filter=\"" + escape_html(key) +
                     "\"><option value=\"\">all</option>";
  for (const auto& [value, text] : options) {
    html += "<option value=\"" + escape_html(value) + "\">" + escape_html(text) + "</option>";
  }
  return html + "</select></label>\n";
}

std::string sort_header(const std::string& label) {
  return "<th scope=\"col\"><button type=\"button\">" + escape_html(label) + "</button></th>";
}

}  // namespace

std::string report_error_key(const SubtaskResult& result) {
  if (result.success) return "none";
  if (result.error_category == ErrorCategory::none) return "unclassified";
  return std::string(to_string(result.error_category));
}

std::string subtask_table_html(const ReportRun& run) {
  const std::string id = "subtasks-" + safe_file_name(run.name);
  std::vector<std::pair<std::string, std::string>> modalities, errors = {{"none", error_label("none")}};
  for (dataset::Modality m : dataset::kModalities) modalities.push_back({std::string(dataset::to_string(m)), modality_label(m)});
  for (ErrorCategory c : kErrorCategories) errors.push_back({std::string(to_string(c)), error_label(std::string(to_string(c)))});
  bool unclassified = false;
  for (const ReportSubtask& s : run.subtasks) unclassified |= report_error_key(s.result) == "unclassified";
  if (unclassified) errors.push_back({"unclassified", error_label("unclassified")});

  std::string html = "<div class=\"filters\" data-table=\"" + escape_html(id) + "\">\n";
  html += select_html("modality", "modality", modalities);
  html += select_html("success", "success", {{"yes", "yes"}, {"no", "no"}});
  html += select_html("error", "error category", errors);
  html += "<span class=\"shown-count muted\">" + std::to_string(run.subtasks.size()) + " subtasks</span>\n</div>\n";
  html += "<table class=\"subtasks sortable\" id=\"" + escape_html(id) + "\">\n<thead><tr>";
  for (const char* label : {"episode", "index", "modality", "category", "success", "SPL (%)", "error category", "steps"}) {
    html += sort_header(label);
  }
  html += "</tr></thead>\n<tbody>\n";
  for (const ReportSubtask& s : run.subtasks) {
    const SubtaskResult& r = s.result;
    const std::string modality(dataset::to_string(r.record.modality));
    const std::string error = report_error_key(r);
    const std::string episode = dataset::scene_file_of(r.record.scene_id) + " / " + r.record.episode_id.str();
    html += "<tr data-scene=\"" + escape_html(r.record.scene_id) + "\" data-episode=\"" +
            escape_html(r.record.episode_id.str()) + "\" data-index=\"" + std::to_string(r.record.subtask_index) +
            "\" data-modality=\"" + escape_html(modality) + "\" data-success=\"" + (r.success ? "yes" : "no") +
            "\" data-error=\"" + escape_html(error) + "\">";
    html += "<td data-sort=\"" + escape_html(cat(episode, "#", 1000000 + r.record.subtask_index)) + "\"><a href=\"" +
            escape_html(run.name + "/" + s.page) + "\">" + escape_html(episode) + "</a></td>";
    html += "<td class=\"num\">" + std::to_string(r.record.subtask_index) + "</td>";
    html += "<td>" + escape_html(modality) + "</td><td>" + escape_html(r.category) + "</td>";
    html += std::string("<td data-sort=\"") + (r.success ? "1" : "0") + "\">" +
            (r.success ? "<span class=\"ok\">yes</span>" : "<span class=\"bad\">no</span>") + "</td>";
    html += "<td class=\"num\" data-sort=\"" + fixed_text(r.spl, 6) + "\">" + fixed_text(100.0 * r.spl, 1) + "</td>";
    html += "<td>" + (r.success ? std::string("--") : escape_html(error_label(error))) + "</td>";
    html += "<td class=\"num\">" + std::to_string(r.high_level_steps) + "</td></tr>\n";
  }
  html += "</tbody>\n</table>\n";
  return html;
}

std::string run_section_html(const ReportRun& run) {
  std::string html = "<section class=\"run\" id=\"run-" + escape_html(safe_file_name(run.name)) + "\">\n";
  html += "<h2>" + escape_html(run.table.label) + " <span class=\"muted\">(" + escape_html(run.name) + ")</span></h2>\n";
  for (const std::string& note : run.notes) html += "<p class=\"note\">" + escape_html(note) + "</p>\n";
  html += "<h3>Manifest</h3>\n" + manifest_html(run);
  html += "<h3>SR and SPL</h3>\n" + scores_html(run);
  html += "<h3>Failed subtasks by error category</h3>\n" + error_chart_html(run);
  html += "<h3>Subtasks</h3>\n<p class=\"muted\">Click a header to sort; the episode links to the subtask's page "
          "(decisions, prompts, images, maps).</p>\n";
  html += subtask_table_html(run);
  return html + "</section>\n";
}

std::string index_html(const std::vector<ReportRun>& runs, const ReportOverview& overview) {
  std::string html = page_begin("stegnav report", "");
  html += "<h1>stegnav report</h1>\n<p>";
  html += escape_html(cat(runs.size(), runs.size() == 1 ? " run: " : " runs: "));
  for (size_t i = 0; i < runs.size(); ++i) {
    html += (i ? ", " : "") + std::string("<a href=\"#run-") + escape_html(safe_file_name(runs[i].name)) + "\">" +
            escape_html(runs[i].table.label + " (" + runs[i].name + ")") + "</a>";
  }
  html += "</p>\n<h2>Tables across runs</h2>\n";
  for (const Table& table : overview.tables) {
    html += table_html(table);
    if (overview.tables_folder.empty()) continue;
    html += "<p class=\"muted\">As a file:";
    for (const char* extension : {".csv", ".md", ".tex"}) {
      const std::string file = overview.tables_folder + "/" + table.name + extension;
      html += " <a href=\"" + escape_html(file) + "\">" + escape_html(table.name + extension) + "</a>";
    }
    html += "</p>\n";
  }
  for (const std::string& figure : overview.figures) {
    html += "<figure class=\"chart-figure\"><img src=\"" + escape_html(figure) + "\" alt=\"" + escape_html(figure) + "\"><figcaption>" +
            escape_html(figure) + "</figcaption></figure>\n";
  }
  for (const ReportRun& run : runs) html += run_section_html(run);
  return html + page_end("");
}

}  // namespace stegnav::results
