#pragma once
// One evaluation's whole configuration, read strictly from a profile file
// (configs/paper.json holds every setting of the paper's appendix;
// configs/default.json lowers the resolution for speed). Without a file the
// defaults are the paper's. Every result names the profile it ran.
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/agent/agent_config.hpp"
#include "stegnav/eval/sim_embodiment.hpp"
#include "stegnav/perception/detector_config.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/simulator.hpp"
#include "stegnav/vlm/vlm_config.hpp"

namespace stegnav::eval {

struct EvalConfig {
  std::string profile = "paper";   // the profile's name, written into every result
  std::uint64_t seed = 1;          // run seed (detector noise, agent tie-breaks, reasoner)
  std::string protocol = "paper";  // success protocol: paper, goat-official, objectnav
  std::string agent = "stegnav";   // stegnav, frontier (no VLM baseline) or oracle (ground truth: an upper bound)
  sim::SimulatorConfig simulator;  // camera 1280x1280, HFOV 120, 1.5 m, tilt -30 (paper)
  double camera_pitch_deg = -30.0;  // the camera's tilt at the start of an episode
  // The navmesh the metrics measure on (d0, stop distance): habitat-sim's
  // settings, GOAT-Bench's agent and rebake by default (radius 0.17, height
  // 1.41, climb 0.1, cell height 0.05); "auto" reads a scene's .navmesh
  // beside its mesh when it was baked with these settings (else bakes, with
  // a warning), "bake" always bakes.
  sim::NavMeshSettings navmesh;
  std::string navmesh_source = "auto";
  perception::DetectorConfig detector;
  EmbodimentConfig embodiment;
  agent::StegnavConfig stegnav;
  vlm::VlmConfig vlm;
  int threads = 1;                 // episodes in parallel (one simulator each)

  EvalConfig();
  // The field list, as a profile file spells it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a);
};

// Reads a profile over the paper defaults; unknown fields are errors naming
// the file and field.
EvalConfig read_eval_config_file(const std::string& path);
EvalConfig read_eval_config(const nlohmann::json& json, const std::string& source);
// Every field of every section, as written into manifest.json and compared
// by --resume (no secrets: the API key is never part of it).
nlohmann::json to_json(const EvalConfig& config);

}  // namespace stegnav::eval
