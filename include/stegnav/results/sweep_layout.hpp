#pragma once
// The paper's cumulative component ablation (Table 3) as a folder layout:
// SWEEP_DIR/<config>/ is one run folder per config, SWEEP_DIR/sweep.json
// lists them with their summaries side by side.
//   none         no scene graph: frontier-only exploration
//   sg           3D scene graph with the category prefilter (the paper's baseline)
//   sg+qig       + query-conditioned instance grounding
//   sg+qig+ofg   + occupancy-aware frontier grounding
//   full         + trajectory-aware dual-window memory (STEGNav)
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace stegnav::results {

constexpr const char* kSweepFile = "sweep.json";

// Which of STEGNav's components are on.
struct Components {
  bool sg = false;   // 3D scene graph (with the category prefilter)
  bool qig = false;  // query-conditioned instance grounding
  bool ofg = false;  // occupancy-aware frontier grounding
  bool dwm = false;  // trajectory-aware dual-window memory
  bool operator==(const Components& o) const { return sg == o.sg && qig == o.qig && ofg == o.ofg && dwm == o.dwm; }
};

// "none", "full" (all four), else the components on joined by '+': "sg+qig", "qig+dwm".
std::string to_string(const Components& components);
// The inverse; also reads "sg+qig+ofg+dwm" as full. Throws stegnav::Error
// naming the bad part ("ablation 'sg+foo': unknown component 'foo' (expected sg, qig, ofg, dwm)").
Components parse_components(const std::string& text);

struct SweepConfig {
  std::string name;        // the run folder's name inside the sweep folder
  Components components;
  std::string description; // one line
};
// The five cumulative configs in the paper's row order: none .. full.
const std::vector<SweepConfig>& sweep_configs();

// One config's entry of sweep.json.
struct SweepEntry {
  SweepConfig config;
  std::string folder;       // the run folder, relative to the sweep folder (= config.name)
  nlohmann::json summary;   // its summary.json; null while the config has not finished
};

struct SweepFile {
  nlohmann::json settings = nlohmann::json::object();  // what the sweep ran with (split, protocol, ...), given by the caller
  std::vector<SweepEntry> entries;  // in sweep_configs() order
};

// Reads each config's SWEEP_DIR/<name>/summary.json (null when absent) and
// writes SWEEP_DIR/sweep.json atomically; returns what it wrote.
SweepFile write_sweep_json(const std::string& sweep_dir, const nlohmann::json& settings);
// Throws naming the file and field for a missing or bad sweep.json.
SweepFile read_sweep_json(const std::string& sweep_dir);

nlohmann::json to_json(const SweepFile& sweep);

}  // namespace stegnav::results
