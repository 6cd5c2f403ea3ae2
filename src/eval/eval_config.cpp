#include "stegnav/eval/eval_config.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::eval {

EvalConfig::EvalConfig() {
  // the paper's appendix: 1280x1280 at HFOV 120, camera 1.5 m tilted -30
  simulator.camera.width_px = 1280;
  simulator.camera.height_px = 1280;
  simulator.camera.hfov_deg = 120.0;
  simulator.body.sensor_height_m = 1.5;
  simulator.render.threads = 1;
  // GOAT-Bench rebakes every scene's navmesh for its agent with a 0.1 m
  // climb and 0.05 m cells in height (goat_bench/task/simulator.py, its
  // experiment configs; docs/navigation.md)
  navmesh = sim::goat_navmesh_settings();
  // mapping keeps pace with rendering: at 1280x1280 every 20th pixel samples
  // the frame as densely as every 4th at 256x256 (docs/mapping.md)
  stegnav.occupancy.pixel_stride = 20;
}

template <typename Archive>
void EvalConfig::serialize(Archive* a) {
  a->field("profile", &profile);
  a->field("seed", &seed);
  a->field("protocol", &protocol);
  a->field("agent", &agent,
           [](const std::string& v) { return v == "stegnav" || v == "frontier" || v == "oracle"; },
           "stegnav, frontier or oracle");
  a->field("threads", &threads, [](int t) { return t >= 1; }, ">= 1");
  a->group("camera", [this](auto* g) {
    g->field("width_px", &simulator.camera.width_px);
    g->field("height_px", &simulator.camera.height_px);
    g->field("hfov_deg", &simulator.camera.hfov_deg);
    g->field("height_m", &simulator.body.sensor_height_m);
    g->field("pitch_deg", &camera_pitch_deg, [](double p) { return p >= -90 && p <= 90; }, "in [-90, 90]");
  });
  a->group("body", [this](auto* g) {
    g->field("forward_step_m", &simulator.body.forward_step_m);
    g->field("turn_deg", &simulator.body.turn_deg);
    g->field("tilt_deg", &simulator.body.tilt_deg);
    g->field("min_pitch_deg", &simulator.body.min_pitch_deg);
    g->field("max_pitch_deg", &simulator.body.max_pitch_deg);
    g->field("allow_sliding", &simulator.body.allow_sliding);
  });
  a->group("render", [this](auto* g) {
    g->field("max_depth_m", &simulator.render.max_depth_m);
    g->field("min_depth_m", &simulator.render.min_depth_m);
    g->field("ambient", &simulator.render.ambient);
    g->field_as(
        "renderer", &simulator.renderer, [](sim::RendererKind k) { return sim::to_string(k); },
        [](const std::string& name) { return sim::parse_renderer_kind(name); });
  });
  a->section("navmesh", &navmesh);
  a->field("navmesh_source", &navmesh_source, [](const std::string& v) { return v == "auto" || v == "bake"; },
           "auto or bake");
  a->section("embodiment", &embodiment);
  a->section("detector", &detector);
  a->section("agent_config", &stegnav);
  a->section("vlm", &vlm);
}

EvalConfig read_eval_config(const nlohmann::json& json, const std::string& source) {
  EvalConfig c;
  JsonFields fields(json, source);
  ConfigReader reader(&fields);
  c.serialize(&reader);
  fields.finish();
  try {
    c.simulator.validate();
    c.navmesh.validate();
  } catch (const Error& e) {
    throw Error(cat(source, ": ", e.what()));
  }
  c.detector.validate(cat(source, ": detector"));
  c.stegnav.validate(cat(source, ": agent_config"));
  c.vlm.validate(cat(source, ": vlm"));
  return c;
}

EvalConfig read_eval_config_file(const std::string& path) { return read_eval_config(read_json_file(path), path); }

nlohmann::json to_json(const EvalConfig& c) { return config_to_json(c); }

}  // namespace stegnav::eval
