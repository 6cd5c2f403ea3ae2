#include <catch2/catch.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/eval/eval_config.hpp"
#include "support/run_command.hpp"

namespace stegnav::eval {

TEST_CASE("eval config: configs/paper.json holds the paper's appendix settings", "[eval]") {
  const EvalConfig c = read_eval_config_file(test::source_dir() + "/configs/paper.json");
  CHECK(c.profile == "paper");
  CHECK(c.simulator.camera.width_px == 1280);
  CHECK(c.simulator.camera.height_px == 1280);
  CHECK(c.simulator.camera.hfov_deg == 120.0);
  CHECK(c.simulator.body.sensor_height_m == 1.5);
  CHECK(c.camera_pitch_deg == -30.0);
  CHECK(c.stegnav.views_per_step == 7);
  CHECK(c.stegnav.view_spacing_deg == 40.0);
  CHECK(c.stegnav.prefilter_max_nodes == 20);
  CHECK(c.stegnav.grounding_max_candidates == 10);
  CHECK(c.stegnav.query_edges == 5);
  CHECK(c.stegnav.short_term_window == 20);
  CHECK(c.stegnav.long_term_window == 8);
  CHECK(c.stegnav.verify_distance_m == 0.8);
  CHECK(c.stegnav.accept_similarity == 0.92);
  CHECK(c.stegnav.reject_similarity == 0.70);
  CHECK(c.stegnav.frontiers.min_cells == 20);
  CHECK(c.stegnav.scene_graph.edge_radius_m == 3.5f);
  CHECK(c.vlm.temperature == 0.95);
  CHECK(c.vlm.max_tokens == 4096);
  CHECK(c.vlm.model == "gpt-5.4-mini");
  // the built-in defaults are the paper's too
  const EvalConfig defaults;
  CHECK(to_json(defaults).at("camera") == to_json(c).at("camera"));
  CHECK(to_json(defaults).at("agent_config") == to_json(c).at("agent_config"));
}

TEST_CASE("eval config: the default profile lowers only the resolution", "[eval]") {
  const EvalConfig paper = read_eval_config_file(test::source_dir() + "/configs/paper.json");
  const EvalConfig def = read_eval_config_file(test::source_dir() + "/configs/default.json");
  CHECK(def.profile == "default");
  CHECK(def.simulator.camera.width_px == 256);
  CHECK(def.simulator.camera.hfov_deg == 120.0);
  nlohmann::json def_agent = to_json(def).at("agent_config");
  nlohmann::json paper_agent = to_json(paper).at("agent_config");
  CHECK(def_agent.at("occupancy_pixel_stride") == 4);  // the same density at a fifth of the side
  CHECK(paper_agent.at("occupancy_pixel_stride") == 20);
  def_agent.erase("occupancy_pixel_stride");
  paper_agent.erase("occupancy_pixel_stride");
  CHECK(def_agent == paper_agent);
  const EvalConfig hm3d = read_eval_config_file(test::source_dir() + "/configs/paper_objectnav.json");
  CHECK(hm3d.protocol == "objectnav");
  CHECK(hm3d.stegnav.frontier_horizon_m == 1.8);
  CHECK(hm3d.stegnav.frontiers.min_cells == 10);
}

TEST_CASE("eval config: a typo names the file and the field", "[eval]") {
  const nlohmann::json typo = {{"camera", {{"widht_px", 640}}}};
  CHECK_THROWS_WITH(read_eval_config(typo, "mine.json"), Catch::Contains("mine.json: camera.widht_px"));
  const nlohmann::json agent = {{"agent", "random"}};
  CHECK_THROWS_WITH(read_eval_config(agent, "mine.json"), Catch::Contains("agent"));
  const nlohmann::json ablation = {{"agent_config", {{"ablation", "most"}}}};
  CHECK_THROWS_WITH(read_eval_config(ablation, "mine.json"), Catch::Contains("unknown ablation 'most'"));
}

}  // namespace stegnav::eval
