#include "stegnav/eval/perception_bench_report.hpp"

#include <array>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::eval {
namespace {

// a figure, or null where it is undefined (NaN)
nlohmann::json figure(double value) { return std::isnan(value) ? nlohmann::json(nullptr) : nlohmann::json(value); }
nlohmann::json percent(double share) { return figure(100.0 * share); }

nlohmann::json to_json(const ApSummary& s) {
  return {{"categories", s.categories}, {"ap_percent", percent(s.ap)}, {"ap50_percent", percent(s.ap50)}};
}

nlohmann::json to_json(const SizeScore& s) {
  return {{"truth", s.truth},           {"truth_found", s.truth_found},
          {"recall", figure(s.recall())}, {"detections", s.detections},
          {"detections_right", s.detections_right}, {"precision", figure(s.precision())}};
}

nlohmann::json to_json(const PersistenceScore& s) {
  return {{"pairs", s.pairs},
          {"repeated", s.repeated},
          {"rate", figure(s.rate())},
          {"occurrences", s.occurrences},
          {"outcomes", s.outcomes},
          {"base_rate", figure(s.base_rate())},
          {"all_pairs", s.all_pairs},
          {"all_pairs_next", s.all_pairs_next},
          {"base_rate_next", figure(s.base_rate_next())},
          {"independent_rate", figure(s.independent_rate())}};
}

nlohmann::json to_json(const PerceptionTargets& t) {
  return {{"model", t.model},
          {"benchmark", t.benchmark},
          {"source", t.source},
          {"ap_percent", t.ap_percent},
          {"ap_rare_percent", t.ap_rare_percent},
          {"ap_common_percent", t.ap_common_percent},
          {"ap_frequent_percent", t.ap_frequent_percent},
          {"miss_persistence_min", t.miss_persistence_min},
          {"detector_cpu_ms_per_256sq_frame_max", t.detector_cpu_ms_per_256sq_frame_max}};
}

// three buckets' scores by name, each with its upper bound (`below_key`;
// null for the last, which has none)
template <typename Bucket, typename Score>
void add_buckets(const std::array<Score, 3>& scores, const std::array<double, 2>& below, const char* below_key,
                 nlohmann::json* out) {
  for (size_t k = 0; k < 3; ++k) {
    nlohmann::json bucket = to_json(scores[k]);
    bucket[below_key] = k < below.size() ? nlohmann::json(below[k]) : nlohmann::json(nullptr);
    (*out)[to_string(static_cast<Bucket>(k))] = bucket;
  }
}

nlohmann::json frequency_json(const DetectionScores& s) {
  nlohmann::json out = to_json(s.overall);
  add_buckets<FrequencyBucket>(s.by_frequency, {kRareMaxViewShare, kCommonMaxViewShare}, "view_share_below", &out);
  return out;
}

nlohmann::json size_json(const DetectionScores& s) {
  nlohmann::json out;
  add_buckets<SizeBucket>(s.by_size, {kSmallMaxShare, kMediumMaxShare}, "frame_share_below", &out);
  out["all"] = to_json(s.all_sizes);
  return out;
}

// Markdown helpers: a number with `decimals`, "–" for null
std::string number(const nlohmann::json& value, int decimals) {
  if (!value.is_number()) return "–";
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value.get<double>());
  return text;
}

std::string bucket_row(const char* name, const char* range, const nlohmann::json& ap, double target) {
  return cat("| AP", name, " (categories in ", range, " of the views; ", ap.at("categories").get<int>(), ") | ",
             number(ap.at("ap_percent"), 1), " | ", number(target, 1), " |\n");
}

std::string persistence_row(const char* name, const nlohmann::json& p) {
  return cat("| ", name, " | ", p.at("pairs").get<long>(), " | ", p.at("repeated").get<long>(), " | ",
             number(p.at("rate"), 3), " | ", number(p.at("independent_rate"), 3), " | ", number(p.at("base_rate"), 3),
             " | ", number(p.at("base_rate_next"), 3), " |\n");
}

}  // namespace

PerceptionTargets read_perception_targets_file(const std::string& path) {
  const nlohmann::json json = read_json_file(path);
  JsonFields fields(json, path);
  PerceptionTargets t;
  if (!fields.has("detector_ap")) throw Error(cat(path, ": detector_ap: missing"));
  JsonFields ap = fields.object("detector_ap");
  t.model = ap.required<std::string>("model");
  t.benchmark = ap.required<std::string>("benchmark");
  t.source = ap.required<std::string>("source");
  t.ap_percent = ap.required<double>("ap_percent");
  t.ap_rare_percent = ap.required<double>("ap_rare_percent");
  t.ap_common_percent = ap.required<double>("ap_common_percent");
  t.ap_frequent_percent = ap.required<double>("ap_frequent_percent");
  ap.finish();
  t.miss_persistence_min = fields.required<double>("miss_persistence_min");
  t.detector_cpu_ms_per_256sq_frame_max = fields.required<double>("detector_cpu_ms_per_256sq_frame_max");
  fields.finish();
  return t;
}

nlohmann::json to_json(const PerceptionBenchReport& report, const PerceptionTargets& targets,
                       const PerceptionBenchContext& context) {
  STEGNAV_CHECK(context.config != nullptr, "the bench report needs its config");
  const DetectionScores& s = report.scores;
  const nlohmann::json config = to_json(*context.config);
  const CameraIntrinsics& camera = context.config->simulator.camera;
  const double frame_px = static_cast<double>(camera.width_px) * camera.height_px;
  nlohmann::json categories = nlohmann::json::array();
  for (const CategoryScore& c : s.categories) {
    categories.push_back({{"category", c.category},
                          {"truth", c.truth},
                          {"views_with", c.views_with},
                          {"view_share", c.view_share},
                          {"frequency", to_string(c.frequency)},
                          {"ap_percent", percent(c.ap)},
                          {"ap50_percent", percent(c.ap50)}});
  }
  return {
      {"scenes_dir", context.scenes_dir},
      {"scenes", report.scenes},
      {"profile", context.profile},
      {"seed", report.seed},
      {"views", s.views},
      {"sequences", report.sequences},
      {"views_per_sequence", report.views_per_sequence},
      {"config", {{"camera", config.at("camera")}, {"body", config.at("body")}, {"render", config.at("render")},
                  {"detector", config.at("detector")}}},
      {"ground_truth",
       {{"objects", s.truth},
        {"ignored_objects", s.truth_ignored},
        {"min_visible_share", kMinTruthShare},
        {"min_visible_px", kMinTruthShare * frame_px},
        {"categories", s.categories.size()}}},
      {"detections", {{"all", s.detections}, {"used", s.detections_used}, {"min_confidence", report.min_confidence}}},
      {"ap", frequency_json(s)},
      {"categories", categories},
      {"by_size", size_json(s)},
      {"labels", {{"matched", s.label_matches}, {"right", s.label_right}, {"accuracy", figure(s.label_accuracy())}}},
      {"false_positives", {{"count", s.false_positives}, {"per_view", figure(s.false_positives_per_view())}}},
      {"persistence",
       {{"area_ratio", {kSimilarAreaMinRatio, kSimilarAreaMaxRatio}},
        {"miss", to_json(s.miss)},
        {"wrong_label", to_json(s.wrong_label)}}},
      {"time",
       {{"detector_cpu_ms_per_frame", report.detector_cpu_ms_per_frame},
        {"detector_cpu_ms_per_256sq_frame", report.detector_cpu_ms_per_frame * 256.0 * 256.0 / frame_px},
        {"render_cpu_ms_per_frame", report.render_cpu_ms_per_frame},
        {"scene_load_s", report.scene_load_s},
        {"wall_s", report.wall_s}}},
      {"targets", to_json(targets)},
  };
}

std::string to_markdown(const nlohmann::json& b) {
  const nlohmann::json& camera = b.at("config").at("camera");
  const nlohmann::json& body = b.at("config").at("body");
  const nlohmann::json& truth = b.at("ground_truth");
  const nlohmann::json& ap = b.at("ap");
  const nlohmann::json& targets = b.at("targets");
  const nlohmann::json& time = b.at("time");
  const nlohmann::json& miss = b.at("persistence").at("miss");
  std::string md = "# Perception bench\n\n";
  md += cat(b.at("scenes").size(), " scenes under ", b.at("scenes_dir").get<std::string>(), ", ",
            b.at("views").get<long>(), " views (", b.at("sequences").get<long>(), " sequences of up to ",
            b.at("views_per_sequence").get<int>(), ", a ", number(body.at("turn_deg"), 0), " degree turn or a ",
            number(body.at("forward_step_m"), 2), " m step apart); ", camera.at("width_px").get<int>(), "x",
            camera.at("height_px").get<int>(), " at HFOV ", number(camera.at("hfov_deg"), 0), ", camera ",
            number(camera.at("height_m"), 2), " m, pitch ", number(camera.at("pitch_deg"), 0), "; profile ",
            b.at("profile").get<std::string>(), ", seed ", b.at("seed").get<std::uint64_t>(), ".\n\n");
  md += cat("Ground truth: ", truth.at("objects").get<long>(), " objects of ", truth.at("categories").get<long>(),
            " categories (visible instances of detectable categories, box = their visible pixels; ",
            truth.at("ignored_objects").get<long>(), " smaller than ", number(truth.at("min_visible_px"), 0),
            " pixels, (10/640)^2 of the frame, ignored). Detections: ", b.at("detections").at("all").get<long>(), ", ",
            b.at("detections").at("used").get<long>(), " at confidence >= ",
            number(b.at("detections").at("min_confidence"), 2),
            " (the scene graph's threshold: the operating point of every figure but AP).\n\n");
  md += "| figure | measured | target |\n|---|---:|---:|\n";
  md += cat("| AP@[.5:.95] (", ap.at("categories").get<int>(), " categories) | ", number(ap.at("ap_percent"), 1), " | ",
            number(targets.at("ap_percent"), 1), " |\n");
  md += cat("| AP50 | ", number(ap.at("ap50_percent"), 1), " | |\n");
  md += bucket_row("r", "< 2 %", ap.at("rare"), targets.at("ap_rare_percent").get<double>());
  md += bucket_row("c", "2-10 %", ap.at("common"), targets.at("ap_common_percent").get<double>());
  md += bucket_row("f", ">= 10 %", ap.at("frequent"), targets.at("ap_frequent_percent").get<double>());
  md += cat("| miss persistence, P(missed again \\| missed) | ", number(miss.at("rate"), 3), " (independent: ",
            number(miss.at("independent_rate"), 3), "; P(missed) ", number(miss.at("base_rate"), 3), ") | >= ",
            number(targets.at("miss_persistence_min"), 2), " |\n");
  md += cat("| label accuracy (matched at IoU 0.5, any label) | ", number(b.at("labels").at("accuracy"), 3), " | |\n");
  md += cat("| false positives per view | ", number(b.at("false_positives").at("per_view"), 3), " | |\n");
  md += cat("| detector CPU ms per frame (per 256x256 frame) | ", number(time.at("detector_cpu_ms_per_frame"), 3), " (",
            number(time.at("detector_cpu_ms_per_256sq_frame"), 3), ") | <= ",
            number(targets.at("detector_cpu_ms_per_256sq_frame_max"), 1), " per 256x256 |\n");
  md += cat("| render CPU ms per frame | ", number(time.at("render_cpu_ms_per_frame"), 3), " | |\n\n");
  md += cat("AP targets: ", targets.at("model").get<std::string>(), ", ", targets.at("benchmark").get<std::string>(),
            " (", targets.at("source").get<std::string>(), ").\n\n");
  md += "## Precision and recall by size (IoU 0.5, same label)\n\n";
  md += "| size (box share of the frame) | truth | recall | detections | precision |\n|---|---:|---:|---:|---:|\n";
  for (const char* size : {"small", "medium", "large", "all"}) {
    const nlohmann::json& s = b.at("by_size").at(size);
    const char* range = std::string(size) == "small"    ? " (< 32^2/640^2)"
                        : std::string(size) == "medium" ? " (< 96^2/640^2)"
                                                        : "";
    md += cat("| ", size, range, " | ", s.at("truth").get<long>(), " | ", number(s.at("recall"), 3), " | ",
              s.at("detections").get<long>(), " | ", number(s.at("precision"), 3), " |\n");
  }
  md += "\n## Persistence (the next view of the same sequence that sees the object at box area ratio 0.5-2)\n\n";
  md += "| outcome | pairs | again | P(again \\| now) | independent views of that size | P(outcome) | "
        "P(outcome in a next view) |\n";
  md += "|---|---:|---:|---:|---:|---:|---:|\n";
  md += persistence_row("missed", miss);
  md += persistence_row("wrong label", b.at("persistence").at("wrong_label"));
  md += cat("\nScenes loaded in ", number(time.at("scene_load_s"), 1), " s; the bench took ",
            number(time.at("wall_s"), 1), " s.\n");
  return md;
}

}  // namespace stegnav::eval
