#include "stegnav/results/tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <filesystem>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/dataset/metrics.hpp"
#include "stegnav/results/bar_chart.hpp"
#include "stegnav/results/paired_comparison.hpp"
#include "stegnav/results/result_reader.hpp"
#include "stegnav/results/sweep_layout.hpp"

namespace stegnav::results {
namespace {

constexpr const char* kReported = "paper (reported)";
constexpr const char* kNone = "--";

// the paper's figures, as printed (percent)
struct ReportedScores {
  double sr, spl;
};
constexpr ReportedScores kPaperMain = {66.3, 39.7};  // Table 1, GOAT-Bench val_unseen
constexpr ReportedScores kPaperHm3dV1 = {64.0, 29.8};  // Table 2
constexpr ReportedScores kPaperHm3dV2 = {69.4, 28.2};
struct ReportedAblationRow {
  const char* config;
  ReportedScores object, language, image, overall;
};
constexpr ReportedAblationRow kPaperAblation[] = {
    {"none", {50.5, 24.0}, {41.8, 22.5}, {44.3, 27.0}, {45.7, 24.5}},
    {"sg", {61.6, 30.5}, {51.6, 32.0}, {54.5, 38.0}, {55.8, 33.4}},
    {"sg+qig", {64.1, 32.0}, {55.6, 35.3}, {58.0, 41.7}, {59.4, 36.2}},
    {"sg+qig+ofg", {70.7, 37.8}, {61.5, 38.6}, {68.2, 47.5}, {66.9, 41.1}},
    {"full", {74.8, 40.8}, {63.7, 38.7}, {73.9, 49.1}, {70.9, 42.7}},
};
// Fig. error: failures per category (kErrorCategories order), SG baseline and STEGNav
constexpr int kPaperBaselineFailures[] = {45, 25, 22, 18, 13};
constexpr int kPaperFullFailures[] = {27, 18, 16, 14, 6};

std::string reported(double value) {
  char text[16];
  std::snprintf(text, sizeof(text), "%.1f", value);
  return text;
}

// a distance as a caption gives it: "1.0", "0.25"
std::string metres_text(double metres) {
  char text[16];
  const bool tenths = std::abs(metres * 10.0 - std::round(metres * 10.0)) < 1e-9;
  std::snprintf(text, sizeof(text), tenths ? "%.1f" : "%.2f", metres);
  return text;
}

dataset::MeanScores modality_scores(const RunSummary& s, dataset::Modality m) {
  const auto found = s.metrics.per_modality.find(m);
  return found == s.metrics.per_modality.end() ? dataset::MeanScores{} : found->second;
}

// SR and SPL cells of a mean; "--" when it averages nothing
void add_scores(std::vector<Cell>* row, const dataset::MeanScores& mean) {
  row->push_back(Cell::of(mean.count ? percent(mean.success_rate) : kNone));
  row->push_back(Cell::of(mean.count ? percent(mean.spl) : kNone));
}

void add_reported(std::vector<Cell>* row, const ReportedScores& scores) {
  row->push_back(Cell::of(reported(scores.sr)));
  row->push_back(Cell::of(reported(scores.spl)));
}

// The simulated detector a run used: its config's detector.model; a run
// from before the model field (issue 20) had the detector now called
// "oracle-masks".
std::string detector_model(const TableRun& run) {
  const nlohmann::json& config = run.manifest.config;
  if (config.contains("detector") && config.at("detector").is_object() && config.at("detector").contains("model") &&
      config.at("detector").at("model").is_string()) {
    return config.at("detector").at("model").get<std::string>();
  }
  return "oracle-masks";
}

std::string detector_label(const std::string& model) {
  return model == "oracle-masks" ? "oracle-masks (ablation: true masks, errors drawn anew each view)" : model;
}

// "profile paper; detector calibrated; protocol paper (success within 1.0 m)"
std::string run_conditions(const std::vector<TableRun>& runs) {
  std::set<std::string> profiles, protocols, detectors;
  for (const TableRun& run : runs) {
    profiles.insert(run.manifest.profile.empty() ? "(none)" : run.manifest.profile);
    detectors.insert(detector_label(detector_model(run)));
    const dataset::SuccessProtocol& p = run.summary.metrics.protocol;
    protocols.insert(cat(p.name, " (success within ", reported(p.success_distance_m), " m, ", p.max_steps,
                         " actions a subtask)"));
  }
  const auto join = [](const std::set<std::string>& parts) {
    std::string text;
    for (const std::string& part : parts) text += (text.empty() ? "" : ", ") + part;
    return text;
  };
  return cat("Runs: profile ", join(profiles), "; detector ", join(detectors), "; protocol ", join(protocols), ".");
}

// the sweep config a run is, by its ablation or its folder's name; -1 if none
int sweep_position(const TableRun& run) {
  for (const std::string& name : {run.manifest.ablation, run.label, run_folder_name(run.folder)}) {
    Components components;
    try {
      components = parse_components(name);
    } catch (const Error&) {
      continue;
    }
    const std::vector<SweepConfig>& configs = sweep_configs();
    for (size_t i = 0; i < configs.size(); ++i) {
      if (configs[i].components == components) return static_cast<int>(i);
    }
  }
  return -1;
}

// sweep_position with the runs of no sweep config last
int sweep_order(const TableRun& run) {
  const int position = sweep_position(run);
  return position < 0 ? static_cast<int>(sweep_configs().size()) : position;
}

}  // namespace

TableRun load_table_run(const std::string& run_dir) {
  TableRun run;
  run.folder = run_dir;
  run.manifest = read_manifest(run_dir);
  const RunResults results = read_run_results(run_dir);
  double wall_seconds = 0.0;
  const std::string summary_path = run_dir + "/" + kSummaryFile;
  if (std::filesystem::is_regular_file(summary_path)) {
    wall_seconds = read_json_file(summary_path).value("wall_seconds", 0.0);
  }
  run.subtasks = results.subtasks;
  run.episodes = results.episodes;
  try {
    run.summary = summarise_run(results.subtasks, results.episodes, dataset::success_protocol(run.manifest.protocol),
                                run.manifest.profile, wall_seconds);
  } catch (const Error& e) {
    throw Error(cat(run_dir, ": ", e.what()));
  }
  if (!run.manifest.agent.empty()) {
    run.label = run.manifest.agent + (run.manifest.ablation.empty() ? "" : " (" + run.manifest.ablation + ")");
    // the oracle sees ground truth: an upper bound, never a method
    if (run.manifest.agent == "oracle") run.label = "oracle (ground truth, upper bound)";
  } else {
    run.label = run_folder_name(run_dir);
  }
  return run;
}

void disambiguate_labels(std::vector<TableRun>* runs) {
  std::map<std::string, int> uses;
  for (const TableRun& run : *runs) ++uses[run.label];
  for (TableRun& run : *runs) {
    if (uses[run.label] > 1) run.label += " [" + run_folder_name(run.folder) + "]";
  }
}

Table main_results_table(const std::vector<TableRun>& runs) {
  Table table;
  table.name = "main_results";
  table.title = "Main results";
  table.caption = cat("SR and SPL (in %) over subtasks, overall and per goal modality. ", run_conditions(runs),
                      " The last row is the paper's STEGNav on GOAT-Bench val_unseen, as reported (overall only).");
  table.groups = {{"", 1}, {"", 1}, {"", 1}, {"Overall", 2}, {"Object", 2}, {"Language", 2}, {"Image", 2}};
  table.columns = {"Method", "Source", "Training-free", "SR", "SPL", "SR", "SPL", "SR", "SPL", "SR", "SPL"};
  for (const TableRun& run : runs) {
    std::vector<Cell> row = {Cell::of(run.label), Cell::of(run_folder_name(run.folder)), Cell::mark(true)};
    add_scores(&row, run.summary.metrics.subtask_mean);
    for (dataset::Modality m : dataset::kModalities) add_scores(&row, modality_scores(run.summary, m));
    table.rows.push_back(row);
  }
  table.rules_before.push_back(table.rows.size());
  std::vector<Cell> paper = {Cell::of("STEGNav"), Cell::of(kReported), Cell::mark(true)};
  add_reported(&paper, kPaperMain);
  for (int i = 0; i < 6; ++i) paper.push_back(Cell::of(kNone));
  table.rows.push_back(paper);
  return table;
}

RunSummary summary_under(const TableRun& run, const dataset::SuccessProtocol& protocol) {
  std::vector<SubtaskResult> rescored = run.subtasks;
  for (SubtaskResult& s : rescored) {
    const dataset::SubtaskScore score = dataset::score_subtask(s.record, protocol);
    s.success = score.success && !s.crashed;
    s.spl = s.success ? score.spl : 0.0;
  }
  return summarise_run(std::move(rescored), run.episodes, protocol, run.manifest.profile, 0.0);
}

Table success_protocols_table(const std::vector<TableRun>& runs) {
  const dataset::SuccessProtocol protocols[] = {dataset::success_protocol("paper"),
                                                dataset::success_protocol("goat-official")};
  Table table;
  table.name = "success_protocols";
  table.title = "Both success protocols";
  std::set<std::string> profiles;
  for (const TableRun& run : runs) profiles.insert(run.manifest.profile);
  table.caption = cat("SR and SPL (in %) of each run scored under the paper's protocol (success within ",
                      metres_text(protocols[0].success_distance_m), " m of a view point) and GOAT-Bench's official one (",
                      metres_text(protocols[1].success_distance_m), " m), both from the run's own lines (the stop distance is "
                      "recorded); Ran under: the protocol the run was evaluated with. Profiles: ",
                      [&] {
                        std::string names;
                        for (const std::string& p : profiles) names += (names.empty() ? "" : ", ") + p;
                        return names;
                      }(),
                      ".");
  table.groups = {{"", 1}, {"", 1}, {"", 1}};
  table.columns = {"Method", "Source", "Ran under"};
  for (const dataset::SuccessProtocol& protocol : protocols) {
    const std::string at = cat(" at ", metres_text(protocol.success_distance_m), " m");
    table.groups.push_back({cat("Overall", at), 2});
    table.groups.push_back({cat("Object", at), 2});
    table.groups.push_back({cat("Language", at), 2});
    table.groups.push_back({cat("Image", at), 2});
    for (int k = 0; k < 4; ++k) {
      table.columns.push_back("SR");
      table.columns.push_back("SPL");
    }
  }
  for (const TableRun& run : runs) {
    std::vector<Cell> row = {Cell::of(run.label), Cell::of(run_folder_name(run.folder)), Cell::of(run.manifest.protocol)};
    for (const dataset::SuccessProtocol& protocol : protocols) {
      const RunSummary summary = summary_under(run, protocol);
      add_scores(&row, summary.metrics.subtask_mean);
      for (dataset::Modality m : dataset::kModalities) add_scores(&row, modality_scores(summary, m));
    }
    table.rows.push_back(row);
  }
  return table;
}

Table objectnav_table(const std::vector<TableRun>& runs) {
  Table table;
  table.name = "objectnav";
  table.title = "Object navigation results";
  table.caption = cat("SR and SPL (in %) of ObjectNav episodes. ", run_conditions(runs),
                      " The last rows are the paper's STEGNav on HM3Dv1 and HM3Dv2, as reported.");
  table.columns = {"Method", "Source", "Training-free", "Split", "SR", "SPL"};
  for (const TableRun& run : runs) {
    std::vector<Cell> row = {Cell::of(run.label), Cell::of(run_folder_name(run.folder)), Cell::mark(true),
                             Cell::of(run.manifest.episodes_dir.empty() ? kNone : run_folder_name(run.manifest.episodes_dir))};
    add_scores(&row, run.summary.metrics.subtask_mean);
    table.rows.push_back(row);
  }
  table.rules_before.push_back(table.rows.size());
  for (const auto& [split, scores] : {std::pair{"HM3Dv1", kPaperHm3dV1}, std::pair{"HM3Dv2", kPaperHm3dV2}}) {
    std::vector<Cell> row = {Cell::of("STEGNav"), Cell::of(kReported), Cell::mark(true), Cell::of(split)};
    add_reported(&row, scores);
    table.rows.push_back(row);
  }
  return table;
}

// the sweep's runs in the order none, sg, sg+qig, sg+qig+ofg, full
std::vector<const TableRun*> in_sweep_order(const std::vector<TableRun>& sweep_runs) {
  std::vector<const TableRun*> ordered;
  for (const TableRun& run : sweep_runs) ordered.push_back(&run);
  std::stable_sort(ordered.begin(), ordered.end(),
                   [](const TableRun* a, const TableRun* b) { return sweep_order(*a) < sweep_order(*b); });
  return ordered;
}

Table ablation_table(const std::vector<TableRun>& sweep_runs) {
  const std::vector<const TableRun*> ordered = in_sweep_order(sweep_runs);
  Table table;
  table.name = "ablation";
  table.title = "Component ablation";
  table.caption = cat("Cumulative ablation, SR and SPL (in %) per modality. QIG: query-conditioned instance grounding, "
                      "OFG: occupancy-aware frontier grounding, DWM: dual-window memory. ",
                      run_conditions(sweep_runs), " The rows marked paper (reported) are the paper's Table 3.");
  table.groups = {{"", 1}, {"Module", 4}, {"Object", 2}, {"Language", 2}, {"Image", 2}, {"Overall", 2}};
  table.columns = {"Config", "3D Scene Graph", "QIG", "OFG", "DWM", "SR", "SPL", "SR", "SPL", "SR", "SPL", "SR", "SPL"};
  const auto component_cells = [](std::vector<Cell>* row, const Components& c) {
    for (bool on : {c.sg, c.qig, c.ofg, c.dwm}) row->push_back(Cell::mark(on));
  };
  for (const TableRun* run : ordered) {
    const int position = sweep_position(*run);
    std::vector<Cell> row = {Cell::of(run->label)};
    if (position >= 0) {
      component_cells(&row, sweep_configs()[position].components);
    } else {
      for (int i = 0; i < 4; ++i) row.push_back(Cell::of("?"));
    }
    for (dataset::Modality m : dataset::kModalities) add_scores(&row, modality_scores(run->summary, m));
    add_scores(&row, run->summary.metrics.subtask_mean);
    table.rows.push_back(row);
  }
  table.rules_before.push_back(table.rows.size());
  for (const ReportedAblationRow& paper : kPaperAblation) {
    std::vector<Cell> row = {Cell::of(cat(paper.config, " ", kReported))};
    component_cells(&row, parse_components(paper.config));
    for (const ReportedScores& scores : {paper.object, paper.language, paper.image, paper.overall}) {
      add_reported(&row, scores);
    }
    table.rows.push_back(row);
  }
  return table;
}

// Not a table of the paper: the ablation rows split by whether an earlier
// subtask of the episode had the same target, where the paper says
// long-term memory (DWM) helps.
Table ablation_targets_table(const std::vector<TableRun>& sweep_runs) {
  const std::vector<const TableRun*> ordered = in_sweep_order(sweep_runs);
  Table table;
  table.name = "ablation_targets";
  table.title = "Component ablation by target history";
  table.caption = cat("SR and SPL (in %) of the ablation rows on subtasks whose target is new to the episode and on "
                      "those whose target an earlier subtask of the episode already had (repeated_target in "
                      "subtasks.jsonl). Not in the paper. ",
                      run_conditions(sweep_runs));
  table.groups = {{"", 1}, {"First target", 3}, {"Repeated target", 3}};
  table.columns = {"Config", "N", "SR", "SPL", "N", "SR", "SPL"};
  for (const TableRun* run : ordered) {
    std::vector<Cell> row = {Cell::of(run->label)};
    for (const dataset::MeanScores* m : {&run->summary.first_targets, &run->summary.repeated_targets}) {
      row.push_back(Cell::of(std::to_string(m->count)));
      add_scores(&row, *m);
    }
    table.rows.push_back(row);
  }
  return table;
}

// "+9.3": a difference of fractions in percentage points, signed
std::string signed_points(double difference) {
  char text[32];
  std::snprintf(text, sizeof(text), "%+.1f", 100.0 * difference);
  return text;
}

Table ablation_paired_table(const std::vector<TableRun>& sweep_runs) {
  const std::vector<const TableRun*> ordered = in_sweep_order(sweep_runs);
  Table table;
  table.name = "ablation_paired";
  table.title = "Component ablation, paired by subtask";
  const PairedOptions bootstrap;
  table.caption = cat("Each step of the sweep compared on the subtasks both runs have: gained (failed before, "
                      "succeeded after) and lost, McNemar's exact two-sided p on them, the SR and SPL differences "
                      "in percentage points and the SPL difference's 95 % paired bootstrap interval (",
                      bootstrap.resamples, " resamples, seed ", bootstrap.seed, "). Not in the paper. ",
                      run_conditions(sweep_runs));
  table.groups = {{"", 3}, {"Subtasks", 3}, {"", 1}, {"Difference", 3}};
  table.columns = {"From", "To", "Subset", "N", "Gained", "Lost", "McNemar p", "SR", "SPL", "SPL 95% CI"};
  std::vector<std::pair<const TableRun*, const TableRun*>> steps;
  for (size_t i = 1; i < ordered.size(); ++i) steps.emplace_back(ordered[i - 1], ordered[i]);
  if (ordered.size() > 2) steps.emplace_back(ordered.front(), ordered.back());
  using Keep = std::function<bool(const SubtaskResult&)>;
  std::vector<std::pair<std::string, Keep>> subsets;
  for (dataset::Modality m : dataset::kModalities) {
    subsets.emplace_back(m == dataset::Modality::description ? "Language" : m == dataset::Modality::object ? "Object" : "Image",
                         [m](const SubtaskResult& r) { return r.record.modality == m; });
  }
  subsets.emplace_back("First target", [](const SubtaskResult& r) { return !r.repeated_target; });
  subsets.emplace_back("Repeated target", [](const SubtaskResult& r) { return r.repeated_target; });
  subsets.emplace_back("Overall", Keep());
  for (const auto& [before, after] : steps) {
    if (!table.rows.empty()) table.rules_before.push_back(table.rows.size());  // a rule between steps
    for (const auto& [name, keep] : subsets) {
      const PairedComparison c = compare_paired(before->subtasks, after->subtasks, keep, bootstrap);
      char p[32];
      std::snprintf(p, sizeof(p), "%.3f", c.mcnemar_p);
      std::vector<Cell> row = {Cell::of(before->label), Cell::of(after->label), Cell::of(name),
                               Cell::of(std::to_string(c.pairs)), Cell::of(std::to_string(c.gained)),
                               Cell::of(std::to_string(c.lost))};
      if (c.pairs == 0) {
        for (int i = 0; i < 4; ++i) row.push_back(Cell::of(kNone));
      } else {
        row.push_back(Cell::of(p));
        row.push_back(Cell::of(signed_points(c.delta_sr)));
        row.push_back(Cell::of(signed_points(c.delta_spl)));
        row.push_back(Cell::of(cat("[", signed_points(c.delta_spl_low), ", ", signed_points(c.delta_spl_high), "]")));
      }
      table.rows.push_back(row);
    }
  }
  return table;
}

Table error_table(const std::vector<TableRun>& runs) {
  Table table;
  table.name = "errors";
  table.title = "Error analysis";
  table.caption = cat("Failed subtasks by primary cause: count and share (in %) of each run's failures. ",
                      run_conditions(runs),
                      " The paper (reported) columns are its figure: the 3D scene-graph baseline and STEGNav on the "
                      "GOAT-Bench val_unseen subset (first episode of each scene).");
  table.groups = {{"", 1}};
  table.columns = {"Category"};
  for (const TableRun& run : runs) {
    table.groups.push_back({run.label, 2});
    table.columns.insert(table.columns.end(), {"count", "share"});
  }
  table.groups.push_back({"SG baseline, paper (reported)", 1});
  table.groups.push_back({"STEGNav, paper (reported)", 1});
  table.columns.insert(table.columns.end(), {"count", "count"});

  bool any_unclassified = false;
  for (const TableRun& run : runs) any_unclassified |= run.summary.failures_by_category.at(ErrorCategory::none) > 0;
  std::vector<ErrorCategory> categories(std::begin(kErrorCategories), std::end(kErrorCategories));
  if (any_unclassified) categories.push_back(ErrorCategory::none);
  const auto share = [](size_t count, size_t total) { return total == 0 ? std::string(kNone) : percent(double(count) / total); };
  for (size_t c = 0; c < categories.size(); ++c) {
    const ErrorCategory category = categories[c];
    std::vector<Cell> row = {Cell::of(category == ErrorCategory::none ? "Unclassified (crash or no analysis)"
                                                                      : std::string(display_name(category)))};
    for (const TableRun& run : runs) {
      const size_t count = run.summary.failures_by_category.at(category);
      row.push_back(Cell::of(std::to_string(count)));
      row.push_back(Cell::of(share(count, run.summary.failures)));
    }
    const bool paper = c < std::size(kPaperBaselineFailures);
    row.push_back(Cell::of(paper ? std::to_string(kPaperBaselineFailures[c]) : kNone));
    row.push_back(Cell::of(paper ? std::to_string(kPaperFullFailures[c]) : kNone));
    table.rows.push_back(row);
  }
  table.rules_before.push_back(table.rows.size());
  std::vector<Cell> total = {Cell::of("Total failures")};
  for (const TableRun& run : runs) {
    total.push_back(Cell::of(std::to_string(run.summary.failures)));
    total.push_back(Cell::of(share(run.summary.failures, run.summary.failures)));
  }
  int baseline = 0, full = 0;
  for (size_t c = 0; c < std::size(kPaperBaselineFailures); ++c) {
    baseline += kPaperBaselineFailures[c];
    full += kPaperFullFailures[c];
  }
  total.push_back(Cell::of(std::to_string(baseline)));
  total.push_back(Cell::of(std::to_string(full)));
  table.rows.push_back(total);
  return table;
}

namespace {

BarChart error_chart(const std::vector<TableRun>& runs) {
  BarChart chart;
  chart.title = "Failed subtasks by primary cause";
  chart.y_label = "failed subtasks";
  chart.group_labels = {"exploration", "memory recall", "grounding", "execution/stop", "instance confusion"};
  for (const TableRun& run : runs) {
    chart.series_labels.push_back(run.label);
    std::vector<double> counts;
    for (ErrorCategory category : kErrorCategories) counts.push_back(run.summary.failures_by_category.at(category));
    chart.values.push_back(counts);
  }
  return chart;
}

BarChart sr_spl_chart(const std::vector<TableRun>& runs) {
  BarChart chart;
  chart.title = "SR and SPL per goal modality";
  chart.y_label = "%";
  chart.y_max = 100.0;
  chart.group_labels = {"Object", "Language", "Image", "Overall"};
  for (const TableRun& run : runs) {
    std::vector<double> sr, spl;
    for (dataset::Modality m : dataset::kModalities) {
      sr.push_back(100.0 * modality_scores(run.summary, m).success_rate);
      spl.push_back(100.0 * modality_scores(run.summary, m).spl);
    }
    sr.push_back(100.0 * run.summary.metrics.subtask_mean.success_rate);
    spl.push_back(100.0 * run.summary.metrics.subtask_mean.spl);
    chart.series_labels.push_back(run.label + " SR");
    chart.values.push_back(sr);
    chart.series_labels.push_back(run.label + " SPL");
    chart.values.push_back(spl);
  }
  return chart;
}

}  // namespace

TablesOutput write_tables(const std::vector<std::string>& run_dirs, const std::string& sweep_dir,
                          const std::string& out_dir) {
  if (run_dirs.empty() && sweep_dir.empty()) throw Error("tables: no run folders and no --sweep given");
  std::vector<TableRun> runs;
  for (const std::string& dir : run_dirs) runs.push_back(load_table_run(dir));
  disambiguate_labels(&runs);
  std::vector<TableRun> sweep_runs;
  if (!sweep_dir.empty()) {
    for (const SweepEntry& entry : read_sweep_json(sweep_dir).entries) {
      const std::string folder = sweep_dir + "/" + entry.folder;
      if (!std::filesystem::is_regular_file(folder + "/" + kManifestFile)) continue;  // not run yet
      sweep_runs.push_back(load_table_run(folder));
      sweep_runs.back().label = entry.config.name;
    }
    // in the paper's row order, whatever order sweep.json lists them in
    std::stable_sort(sweep_runs.begin(), sweep_runs.end(),
                     [](const TableRun& a, const TableRun& b) { return sweep_order(a) < sweep_order(b); });
  }

  std::vector<TableRun> goat, objectnav, error_runs;
  for (const TableRun& run : runs) (run.manifest.protocol == "objectnav" ? objectnav : goat).push_back(run);
  error_runs = goat;
  for (const TableRun& run : sweep_runs) {
    if (run.label == "sg" || run.label == "full") {
      error_runs.push_back(run);
      error_runs.back().label = run.label + " (sweep)";
    }
  }

  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw Error(cat(out_dir, ": cannot create: ", ec.message()));
  TablesOutput output;
  const auto emit = [&](const Table& table) {
    write_table(out_dir, table);
    for (const char* extension : {".csv", ".md", ".tex"}) output.files.push_back(out_dir + "/" + table.name + extension);
    output.markdown += to_markdown(table) + "\n";
  };
  if (!goat.empty()) {
    emit(main_results_table(goat));
    emit(success_protocols_table(goat));
  }
  if (!objectnav.empty()) emit(objectnav_table(objectnav));
  if (!sweep_runs.empty()) {
    emit(ablation_table(sweep_runs));
    emit(ablation_targets_table(sweep_runs));
    if (sweep_runs.size() >= 2) emit(ablation_paired_table(sweep_runs));
  }
  if (!error_runs.empty()) {
    emit(error_table(error_runs));
    write_bar_chart(out_dir + "/errors.png", error_chart(error_runs));
    output.files.push_back(out_dir + "/errors.png");
  }
  std::vector<TableRun> chart_runs = goat.empty() ? sweep_runs : goat;
  if (!chart_runs.empty()) {
    write_bar_chart(out_dir + "/sr_spl.png", sr_spl_chart(chart_runs));
    output.files.push_back(out_dir + "/sr_spl.png");
  }
  return output;
}

}  // namespace stegnav::results
