#pragma once
// What `stegnav perception bench` prints: every figure of a bench report as
// one JSON object, or a Markdown table, beside the target figures of
// configs/perception_targets.json.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/eval/perception_bench.hpp"

namespace stegnav::eval {

// The figures a detector should reach (configs/perception_targets.json).
struct PerceptionTargets {
  std::string model;       // the detector the AP targets are of
  std::string benchmark;   // where they were measured
  std::string source;      // the table they are read from (a URL)
  double ap_percent = 0.0;           // COCO AP@[.5:.95] (in percent)
  double ap_rare_percent = 0.0;      // LVIS APr
  double ap_common_percent = 0.0;    // LVIS APc
  double ap_frequent_percent = 0.0;  // LVIS APf
  double miss_persistence_min = 0.0;   // P(missed again | missed), at least
  double detector_cpu_ms_per_256sq_frame_max = 0.0;  // detector cost, at most
};

// Reads the file strictly: every field required, no other.
PerceptionTargets read_perception_targets_file(const std::string& path);

// What the report names besides the figures.
struct PerceptionBenchContext {
  std::string scenes_dir;
  std::string profile;       // the profile file read
  const EvalConfig* config = nullptr;
};

// Every figure (rates in [0, 1], AP in percent, null where undefined: no
// truth, no detection), the settings they were measured with and the targets.
nlohmann::json to_json(const PerceptionBenchReport& report, const PerceptionTargets& targets,
                       const PerceptionBenchContext& context);
// The figures of to_json()'s object as Markdown tables, the targets beside.
std::string to_markdown(const nlohmann::json& bench);

}  // namespace stegnav::eval
