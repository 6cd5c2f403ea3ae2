#include <catch2/catch.hpp>

#include <functional>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"

#include "stegnav/core/error.hpp"
#include "stegnav/eval/eval_config.hpp"
#include "stegnav/results/manifest.hpp"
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
  CHECK(def_agent.at("occupancy").at("pixel_stride") == 4);  // the same density at a fifth of the side
  CHECK(paper_agent.at("occupancy").at("pixel_stride") == 20);
  def_agent["occupancy"].erase("pixel_stride");
  paper_agent["occupancy"].erase("pixel_stride");
  CHECK(def_agent == paper_agent);
  const EvalConfig hm3d = read_eval_config_file(test::source_dir() + "/configs/paper_objectnav.json");
  CHECK(hm3d.protocol == "objectnav");
  CHECK(hm3d.stegnav.frontier_horizon_m == 1.8);
  CHECK(hm3d.stegnav.frontiers.min_cells == 10);
}

TEST_CASE("eval config: configs/goat_bench.json holds GOAT-Bench's own task settings", "[eval]") {
  // goat-bench config/tasks/goat_stretch_hm3d.yaml (docs/evaluation.md, "Profiles")
  const EvalConfig c = read_eval_config_file(test::source_dir() + "/configs/goat_bench.json");
  CHECK(c.profile == "goat_bench");
  CHECK(c.protocol == "goat-official");  // success 0.25 m to the view points
  CHECK(c.simulator.camera.width_px == 360);
  CHECK(c.simulator.camera.height_px == 640);
  CHECK(c.simulator.camera.hfov_deg == 42.0);
  CHECK(c.simulator.body.sensor_height_m == 1.31);
  CHECK(c.camera_pitch_deg == 0.0);
  CHECK(c.simulator.body.forward_step_m == 0.25);
  CHECK(c.simulator.body.turn_deg == 30.0);
  CHECK(c.simulator.body.tilt_deg == 30.0);
  CHECK_FALSE(c.simulator.body.allow_sliding);  // allow_sliding: False
  // the navmesh GOAT-Bench rebakes (goat_bench/task/simulator.py, config/experiments/*.yaml)
  CHECK(c.navmesh.agent_radius_m == 0.17);
  CHECK(c.navmesh.agent_height_m == 1.41);
  CHECK(c.navmesh.agent_max_climb_m == 0.1);
  CHECK(c.navmesh.cell_height_m == 0.05);
  CHECK(c.navmesh.cell_size_m == 0.05);
  CHECK(c.navmesh_source == "auto");
}

TEST_CASE("eval config: a typo names the file and the field", "[eval]") {
  const nlohmann::json typo = {{"camera", {{"widht_px", 640}}}};
  CHECK_THROWS_WITH(read_eval_config(typo, "mine.json"), Catch::Contains("mine.json: camera.widht_px"));
  const nlohmann::json agent = {{"agent", "random"}};
  CHECK_THROWS_WITH(read_eval_config(agent, "mine.json"), Catch::Contains("agent"));
  const nlohmann::json ablation = {{"agent_config", {{"ablation", "most"}}}};
  CHECK_THROWS_WITH(read_eval_config(ablation, "mine.json"), Catch::Contains("unknown ablation 'most'"));
}

TEST_CASE("eval config: what the manifest writes reads back to the same config, every field", "[eval]") {
  for (const char* profile : {"paper.json", "default.json", "paper_objectnav.json", "goat_bench.json"}) {
    INFO(profile);
    const EvalConfig c = read_eval_config_file(test::source_dir() + "/configs/" + profile);
    const nlohmann::json written = to_json(c);
    CHECK(to_json(read_eval_config(written, "manifest.json: config")) == written);
  }
  // every section is there, nested as a profile spells it
  const nlohmann::json j = to_json(EvalConfig{});
  for (const char* section : {"camera", "body", "render", "navmesh", "embodiment", "detector", "agent_config", "vlm"}) {
    CHECK(j.at(section).is_object());
  }
  CHECK(j.at("agent_config").at("planner").at("start_search_radius_m") == 0.5);
  CHECK(j.at("agent_config").at("arrive_distance_m") == 0.6);
  CHECK(j.at("agent_config").at("scene_graph").at("projection").at("stride_px") == 2);
  CHECK(j.at("detector").at("model") == "calibrated");
  CHECK(j.at("detector").at("calibrated").at("confusions").at("table").at("desk") == 0.08);
  CHECK(j.at("detector").at("oracle_masks").at("confusions").at("table").at("desk") == 0.1);
  CHECK(j.at("detector").at("vocabulary").size() == perception::default_vocabulary().size());
  CHECK(j.at("vlm").at("retries").at("max_retries") == 4);
  CHECK(j.at("vlm").at("offline").at("navigation").at("revisit_penalty").is_number());
}

TEST_CASE("eval config: --resume refuses a change in any section, naming the field", "[eval]") {
  const EvalConfig base = read_eval_config_file(test::source_dir() + "/configs/default.json");
  struct Change {
    const char* field;  // dotted path, as the message names it
    std::function<void(EvalConfig*)> apply;
  };
  const std::vector<Change> changes = {
      {"seed", [](EvalConfig* c) { c->seed = 7; }},
      {"camera.width_px", [](EvalConfig* c) { c->simulator.camera.width_px = 320; }},
      {"camera.pitch_deg", [](EvalConfig* c) { c->camera_pitch_deg = -20; }},
      {"body.turn_deg", [](EvalConfig* c) { c->simulator.body.turn_deg = 15; }},
      {"render.renderer", [](EvalConfig* c) { c->simulator.renderer = sim::RendererKind::osmesa; }},
      {"navmesh.agent_radius_m", [](EvalConfig* c) { c->navmesh.agent_radius_m = 0.2; }},
      {"body.allow_sliding", [](EvalConfig* c) { c->simulator.body.allow_sliding = true; }},
      {"embodiment.max_actions", [](EvalConfig* c) { c->embodiment.max_actions = 400; }},
      {"detector.oracle_masks.false_positives_per_view", [](EvalConfig* c) { c->detector.oracle_masks.false_positives_per_view = 0.2; }},
      {"detector.calibrated.confusions.chair.stool", [](EvalConfig* c) { c->detector.calibrated.confusions["chair"]["stool"] = 0.2; }},
      {"agent_config.ablation", [](EvalConfig* c) { c->stegnav.ablation = agent::parse_ablation("sg"); }},
      {"agent_config.arrive_distance_m", [](EvalConfig* c) { c->stegnav.arrive_distance_m = 0.5; }},
      {"agent_config.object_commit_segments", [](EvalConfig* c) { c->stegnav.object_commit_segments = 3; }},
      {"agent_config.room_priors_path", [](EvalConfig* c) { c->stegnav.room_priors_path = "rooms.json"; }},
      {"agent_config.planner.agent_radius_m", [](EvalConfig* c) { c->stegnav.planner.agent_radius_m = 0.3; }},
      {"agent_config.occupancy.max_range_m", [](EvalConfig* c) { c->stegnav.occupancy.max_range_m = 4; }},
      {"agent_config.frontiers.id_match_distance_m", [](EvalConfig* c) { c->stegnav.frontiers.id_match_distance_m = 2; }},
      {"agent_config.scene_graph.projection.stride_px", [](EvalConfig* c) { c->stegnav.scene_graph.projection.stride_px = 3; }},
      {"vlm.max_tokens", [](EvalConfig* c) { c->vlm.max_tokens = 1024; }},
      {"vlm.image.size_px", [](EvalConfig* c) { c->vlm.image.size_px = 256; }},
      {"vlm.retries.max_retries", [](EvalConfig* c) { c->vlm.retries.max_retries = 1; }},
      {"vlm.offline.noise", [](EvalConfig* c) { c->vlm.offline.noise = 0.1; }},
      {"vlm.offline.navigation.revisit_penalty", [](EvalConfig* c) { c->vlm.offline.navigation.revisit_penalty = 0.9; }},
  };
  results::Manifest previous;
  previous.config = to_json(base);
  for (const Change& change : changes) {
    INFO(change.field);
    EvalConfig changed = base;
    change.apply(&changed);
    results::Manifest now = previous;
    now.config = to_json(changed);
    const std::vector<ConfigDifference> differences = config_differences(now.config, previous.config);
    REQUIRE(differences.size() == 1);
    const ConfigDifference& d = differences.front();
    CHECK(d.path == change.field);
    CHECK_THROWS_WITH(results::check_compatible(previous, now, results::Compatibility::resume, "RUN/manifest.json",
                                                "--resume"),
                      cat("--resume: ", change.field, " is ", d.here.dump(), " here but ", d.there.dump(),
                          " in RUN/manifest.json"));
  }
}

}  // namespace stegnav::eval
