#include "stegnav/eval/eval_config.hpp"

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
  nav.agent_radius_m = 0.17;  // GOAT-Bench's body
  // mapping keeps pace with rendering: at 1280x1280 every 20th pixel samples
  // the frame as densely as every 4th at 256x256 (docs/mapping.md)
  stegnav.occupancy.pixel_stride = 20;
}

EvalConfig read_eval_config(const nlohmann::json& json, const std::string& source) {
  EvalConfig c;
  JsonFields f(json, source);
  f.read("profile", &c.profile);
  f.read("seed", &c.seed);
  f.read("protocol", &c.protocol);
  f.read("agent", &c.agent,
         [](const std::string& a) { return a == "stegnav" || a == "frontier" || a == "oracle"; },
         "stegnav, frontier or oracle");
  f.read("threads", &c.threads, [](int t) { return t >= 1; }, ">= 1");
  if (f.has("camera")) {
    JsonFields cam = f.object("camera");
    cam.read("width_px", &c.simulator.camera.width_px);
    cam.read("height_px", &c.simulator.camera.height_px);
    cam.read("hfov_deg", &c.simulator.camera.hfov_deg);
    cam.read("height_m", &c.simulator.body.sensor_height_m);
    cam.read("pitch_deg", &c.camera_pitch_deg, [](double p) { return p >= -90 && p <= 90; }, "in [-90, 90]");
    cam.finish();
  }
  if (f.has("body")) {
    JsonFields body = f.object("body");
    body.read("forward_step_m", &c.simulator.body.forward_step_m);
    body.read("turn_deg", &c.simulator.body.turn_deg);
    body.read("tilt_deg", &c.simulator.body.tilt_deg);
    body.finish();
  }
  if (f.has("render")) {
    JsonFields render = f.object("render");
    render.read("max_depth_m", &c.simulator.render.max_depth_m);
    render.read("ambient", &c.simulator.render.ambient);
    std::string renderer = sim::to_string(c.simulator.renderer);
    render.read("renderer", &renderer);
    try {
      c.simulator.renderer = sim::parse_renderer_kind(renderer);
    } catch (const Error& e) {
      throw Error(cat(render.where("renderer"), ": ", e.what()));
    }
    render.finish();
  }
  if (f.has("nav")) {
    JsonFields nav = f.object("nav");
    nav.read("cell_size_m", &c.nav.cell_size_m);
    nav.read("agent_radius_m", &c.nav.agent_radius_m);
    nav.read("agent_height_m", &c.nav.agent_height_m);
    nav.read("max_climb_m", &c.nav.max_climb_m);
    nav.finish();
  }
  if (f.has("embodiment")) {
    JsonFields e = f.object("embodiment");
    e.read("min_visible_pixels", &c.embodiment.min_visible_pixels);
    e.read("seen_max_depth_m", &c.embodiment.seen_max_depth_m);
    e.finish();
  }
  if (f.has("detector")) c.detector = perception::read_simulated_detector_config(f.object("detector"));
  if (f.has("agent_config")) c.stegnav = agent::read_stegnav_config(f.object("agent_config"));
  if (f.has("vlm")) c.vlm = vlm::read_vlm_config(f.object("vlm"));
  f.finish();
  try {
    c.simulator.validate();
    c.nav.validate();
  } catch (const Error& e) {
    throw Error(cat(source, ": ", e.what()));
  }
  return c;
}

EvalConfig read_eval_config_file(const std::string& path) { return read_eval_config(read_json_file(path), path); }

nlohmann::json to_json(const EvalConfig& c) {
  const agent::StegnavConfig& s = c.stegnav;
  return {
      {"profile", c.profile},
      {"seed", c.seed},
      {"protocol", c.protocol},
      {"agent", c.agent},
      {"threads", c.threads},
      {"camera",
       {{"width_px", c.simulator.camera.width_px},
        {"height_px", c.simulator.camera.height_px},
        {"hfov_deg", c.simulator.camera.hfov_deg},
        {"height_m", c.simulator.body.sensor_height_m},
        {"pitch_deg", c.camera_pitch_deg}}},
      {"body",
       {{"forward_step_m", c.simulator.body.forward_step_m},
        {"turn_deg", c.simulator.body.turn_deg},
        {"tilt_deg", c.simulator.body.tilt_deg}}},
      {"render",
       {{"max_depth_m", c.simulator.render.max_depth_m},
        {"ambient", c.simulator.render.ambient},
        {"renderer", sim::to_string(c.simulator.renderer)}}},
      {"nav",
       {{"cell_size_m", c.nav.cell_size_m},
        {"agent_radius_m", c.nav.agent_radius_m},
        {"agent_height_m", c.nav.agent_height_m},
        {"max_climb_m", c.nav.max_climb_m}}},
      {"embodiment",
       {{"min_visible_pixels", c.embodiment.min_visible_pixels},
        {"seen_max_depth_m", c.embodiment.seen_max_depth_m}}},
      {"agent_config",
       {{"ablation", s.ablation.name()},
        {"prompts_dir", s.prompts_dir},
        {"views_per_step", s.views_per_step},
        {"view_spacing_deg", s.view_spacing_deg},
        {"min_budget", s.min_budget},
        {"budget_sqrt_factor", s.budget_sqrt_factor},
        {"prefilter_max_nodes", s.prefilter_max_nodes},
        {"grounding_max_candidates", s.grounding_max_candidates},
        {"query_edges", s.query_edges},
        {"rerank_min_gain", s.rerank_min_gain},
        {"max_frontier_anchors", s.max_frontier_anchors},
        {"anchor_radius_m", s.anchor_radius_m},
        {"short_term_window", s.short_term_window},
        {"long_term_window", s.long_term_window},
        {"verify_distance_m", s.verify_distance_m},
        {"accept_similarity", s.accept_similarity},
        {"reject_similarity", s.reject_similarity},
        {"association_radius_m", s.association_radius_m},
        {"object_horizon_m", s.object_horizon_m},
        {"frontier_horizon_m", s.frontier_horizon_m},
        {"verify_last_steps", s.verify_last_steps},
        {"occupancy_resolution_m", s.occupancy.resolution_m},
        {"occupancy_pixel_stride", s.occupancy.pixel_stride},
        {"frontier_min_cells", s.frontiers.min_cells},
        {"frontier_max_span_deg", s.frontiers.max_span_deg},
        {"frontier_gain_dilation_m", s.frontiers.gain_dilation_m},
        {"scene_graph_edge_radius_m", s.scene_graph.edge_radius_m}}},
      {"vlm",
       {{"backend", c.vlm.backend},
        {"model", c.vlm.model},
        {"base_url", c.vlm.base_url},
        {"api_key_env", c.vlm.api_key_env},
        {"temperature", c.vlm.temperature},
        {"max_tokens", c.vlm.max_tokens},
        {"n", c.vlm.n},
        {"offline_seed", c.vlm.offline.seed},
        {"cache_dir", c.vlm.cache_dir}}},
  };
}

}  // namespace stegnav::eval
