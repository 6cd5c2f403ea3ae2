#include <catch2/catch.hpp>

#include <limits>

#include <nlohmann/json.hpp>

#include "stegnav/agent/agent_config.hpp"
#include "stegnav/agent/event_graph.hpp"
#include "stegnav/core/query.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::agent {

TEST_CASE("event graph: serialised in the paper's order with two decimals", "[agent]") {
  EventGraph g;
  g.query = {"chair", "image"};
  g.agent = {Vec2f(1.234f, -4.5f), 90.0, 3, 50};
  ObjectRow o;
  o.id = 12;
  o.category = "chair";
  o.room = "bedroom";
  o.position_m = Vec3f(1.2f, 0.449f, -3.1f);
  o.relevance = 0.871;
  o.description = "red \"chair\"";
  o.navigation = true;
  o.reachable = true;
  o.path_cost_m = 3.4;
  o.image = 2;
  g.objects = {o};
  FrontierRow f;
  f.id = 3;
  f.position_xz = Vec2f(2.1f, -5.0f);
  f.navigation = true;
  f.reachable = false;
  f.path_cost_m = std::numeric_limits<double>::infinity();
  f.gain_m2 = 6.3;
  f.anchors = {{12, "chair"}, {7, "bed"}};
  f.image = 1;
  g.frontiers = {f};
  g.relations = {RelationRow{12, "chair", 7, "bed", 1.2, 2}};
  g.temporal = true;
  g.recent_events = {RecentEventRow{"Frontier 2", Vec2f(0, 0), Vec2f(2, -1.5f), 2.6, {"living_room"}, "reached"}};
  g.images = {EvidenceImage{"step 3 view 0", RgbImage(2, 2)}, EvidenceImage{"object 12 chair", RgbImage(2, 2)}};
  const std::string expected =
      "Query Event: target chair, modality image\n"
      "Agent Node: position (1.23, -4.50), heading 90 deg, step 3 of 50\n"
      "Object Nodes:\n"
      "Object 12: chair, room bedroom, position (1.20, -3.10, 0.45), relevance 0.87, description \"red 'chair'\", "
      "reachable yes, path cost 3.40 m, image 2\n"
      "Frontier Nodes:\n"
      "Frontier 3: position (2.10, -5.00), reachable no, path cost inf m, gain 6.30 m2, visited no, anchors [12 chair, "
      "7 bed], image 1\n"
      "Object Relations:\n"
      "12 chair -- 7 bed, 1.20 m, image 2\n"
      "Recent Events:\n"
      "Event 1: Frontier 2, from (0.00, 0.00) to (2.00, -1.50), travelled 2.60 m, regions [living_room], outcome reached\n"
      "Historical Anchors:\n"
      "(none)\n"
      "Visual Evidence:\n"
      "Image 1: step 3 view 0\n"
      "Image 2: object 12 chair";
  CHECK(serialize(g) == expected);
  const auto items = image_list(g);
  REQUIRE(items.size() == 2);
  CHECK(items[1].text == "Image 2: object 12 chair");
}

TEST_CASE("event graph: without DWM and OFG the temporal sections and navigation attributes are absent", "[agent]") {
  EventGraph g;
  g.query = {"bed", "object"};
  FrontierRow f;
  f.id = 1;
  f.position_xz = Vec2f(0.5f, 0.25f);
  f.image = 0;
  g.frontiers = {f};
  const std::string text = serialize(g);
  CHECK(text.find("Recent Events") == std::string::npos);
  CHECK(text.find("Historical Anchors") == std::string::npos);
  CHECK(text.find("Frontier 1: position (0.50, 0.25)\n") != std::string::npos);
  CHECK(text.find("Object Nodes:\n(none)") != std::string::npos);
}

TEST_CASE("agent config: the five ablations, the budget and strict reading", "[agent]") {
  for (const char* name : kAblationNames) CHECK(parse_ablation(name).name() == name);
  CHECK_FALSE(parse_ablation("none").scene_graph);
  CHECK(parse_ablation("sg+qig").qig);
  CHECK_FALSE(parse_ablation("sg+qig").ofg);
  CHECK_THROWS_WITH(parse_ablation("all"), Catch::Contains("unknown ablation 'all'"));
  StegnavConfig c;
  CHECK(step_budget(c, 100.0) == 50);    // max(50, floor(2 * 10))
  CHECK(step_budget(c, 1000.0) == 63);   // floor(2 * 31.62)
  const nlohmann::json bad = {{"views_per_step", 7}, {"view_spacing", 40}};
  CHECK_THROWS_WITH(read_stegnav_config(JsonFields(bad, "p.json")), Catch::Contains("p.json: view_spacing"));
  const nlohmann::json range = {{"short_term_window", 0}};
  CHECK_THROWS_WITH(read_stegnav_config(JsonFields(range, "p.json")), Catch::Contains("short_term_window = 0"));
  const nlohmann::json good = {{"ablation", "sg"}, {"frontiers", {{"min_cells", 10}}}};
  const StegnavConfig read = read_stegnav_config(JsonFields(good, "p.json"));
  CHECK(read.ablation.name() == "sg");
  CHECK(read.frontiers.min_cells == 10);
}

TEST_CASE("query: the question always names the category", "[agent]") {
  Query q;
  q.category = "chair";
  CHECK(q.question() == "Can you find the chair?");
  q.modality = QueryModality::description;
  q.description = "the red chair in the bedroom";
  CHECK(q.question() == "Can you find the chair exactly described as: \"the red chair in the bedroom\"?");
  q.modality = QueryModality::image;
  CHECK(q.question() == "Can you find the chair shown in the reference image?");
  CHECK(parse_query_modality("language") == QueryModality::description);
  CHECK_THROWS(parse_query_modality("audio"));
}

}  // namespace stegnav::agent
