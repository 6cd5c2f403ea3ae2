#include "stegnav/mapping/scene_graph.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "mapping/rendered_views.hpp"
#include "mapping/synthetic_views.hpp"
#include "support/mesh_builders.hpp"
#include "support/scene_files.hpp"

namespace stegnav::mapping {
namespace {

// a chair of two boxes (seat block and back rest), 0.5 m wide, 0.9 m tall,
// standing at (x, 0, z) with its back towards -z
void add_chair(TriangleMesh* mesh, float x, float z, std::uint32_t material) {
  test::add_box(mesh, Vec3f(x - 0.25f, 0.0f, z - 0.25f), Vec3f(x + 0.25f, 0.45f, z + 0.25f), material);
  test::add_box(mesh, Vec3f(x - 0.25f, 0.45f, z - 0.25f), Vec3f(x + 0.25f, 0.9f, z - 0.17f), material);
}

// an 8 m x 8 m room with a chair (instance 4, material 3) at each of
// `chairs`, all of one colour; instance 4 + k is chair k
sim::SceneAssetPtr chair_room(const std::vector<Vec2f>& chairs) {
  TriangleMesh mesh = test::make_room(8.0f, 8.0f, 3.0f, 0.1f);
  std::vector<std::uint32_t> instance_of_material = {1, 2, 3};
  std::vector<std::string> categories = {"floor", "wall", "ceiling"};
  for (const Vec2f& c : chairs) {
    const std::uint32_t material = test::add_material(&mesh, cat("chair", categories.size()), Vec3f(0.7f, 0.2f, 0.1f));
    add_chair(&mesh, c.x(), c.y(), material);
    instance_of_material.push_back(static_cast<std::uint32_t>(categories.size() + 1));
    categories.push_back("chair");
  }
  const auto triangle_instance = test::instances_by_material(mesh, instance_of_material);
  return sim::make_scene_asset("chairs", std::move(mesh), triangle_instance, test::make_annotations(categories));
}

std::vector<const ObjectNode*> of_category(const SceneGraph& graph, const std::string& category) {
  std::vector<const ObjectNode*> out;
  for (const ObjectNode& n : graph.nodes()) {
    if (n.category == category) out.push_back(&n);
  }
  return out;
}

// nodes that the view's own detections account for
int chair_detections(const View& view) {
  int n = 0;
  for (const Detection& d : view.detections) n += d.category == "chair" ? 1 : 0;
  return n;
}

const Vec3f kEye(0.0f, 1.5f, 0.0f);

}  // namespace

TEST_CASE("two rendered views of one chair become one node", "[mapping]") {
  test::ViewRenderer renderer(chair_room({Vec2f(0.0f, -1.0f)}), test::quiet_detector_config());
  const Vec3f chair(0.0f, 0.45f, -1.0f);
  SceneGraph graph;
  // from the front-right and from the left, 2 to 3 m away, looking down 30 degrees
  const View a = renderer.view(test::camera_at(Vec3f(1.2f, 1.5f, 1.0f), chair, -30.0));
  const View b = renderer.view(test::camera_at(Vec3f(-2.2f, 1.5f, -0.5f), chair, -30.0));
  REQUIRE(chair_detections(a) == 1);
  REQUIRE(chair_detections(b) == 1);
  graph.integrate(a, 0);
  graph.integrate(b, 1);
  const auto chairs = of_category(graph, "chair");
  REQUIRE(chairs.size() == 1);
  const ObjectNode& node = *chairs[0];
  CHECK(node.observations == 2);
  CHECK(node.first_seen_step == 0);
  CHECK(node.last_seen_step == 1);
  CHECK(to_int(node.id) == 1);
  // the box is the chair's (0.5 x 0.9 x 0.5 m at (0, 0.45, -1)) within a few cm
  CHECK((node.center() - chair).norm() < 0.15f);
  CHECK(node.box.size_m().x() == Approx(0.5f).margin(0.12));
  CHECK(node.box.size_m().y() == Approx(0.9f).margin(0.15));
  CHECK(node.box.size_m().z() == Approx(0.5f).margin(0.12));
  // a feature of unit length, and a crop no bigger than the frame
  double norm2 = 0.0;
  for (float v : node.feature) norm2 += v * v;
  CHECK(norm2 == Approx(1.0).margin(1e-4));
  CHECK(!node.best_crop.empty());
  CHECK(node.best_crop_score > 100.0f);
  CHECK(graph.find(node.id) == &node);
  CHECK(graph.find(ObjectId{99}) == nullptr);
}

TEST_CASE("two identical chairs in different places stay two nodes", "[mapping]") {
  const std::vector<Vec2f> places = {Vec2f(-0.45f, -1.5f), Vec2f(0.45f, -1.5f)};  // 0.4 m apart
  test::ViewRenderer renderer(chair_room(places), test::quiet_detector_config());
  const Vec3f middle(0.0f, 0.45f, -1.5f);
  SceneGraph graph;
  int step = 0;
  for (const Vec3f& eye : {Vec3f(0.0f, 1.5f, 1.0f), Vec3f(-1.5f, 1.5f, 0.5f), Vec3f(1.5f, 1.5f, 0.5f)}) {
    const View view = renderer.view(test::camera_at(eye, middle, -30.0));
    REQUIRE(chair_detections(view) == 2);
    graph.integrate(view, step++);
  }
  graph.merge_duplicates();
  const auto chairs = of_category(graph, "chair");
  REQUIRE(chairs.size() == 2);
  for (const Vec2f& p : places) {
    int near = 0;
    for (const ObjectNode* n : chairs) {
      const Vec3f c = n->center();
      if ((Vec2f(c.x(), c.z()) - p).norm() < 0.15f) ++near;
    }
    CHECK(near == 1);
  }
  for (const ObjectNode* n : chairs) CHECK(n->observations == 3);
  // their appearance alone could not tell them apart
  CHECK(perception::cosine_similarity(chairs[0]->feature, chairs[1]->feature) > 0.8f);
}

TEST_CASE("merge_duplicates joins an artificially split node and records the survivor", "[mapping]") {
  test::ViewRenderer renderer(chair_room({Vec2f(0.5f, -1.0f)}), test::quiet_detector_config());
  const Vec3f chair(0.5f, 0.45f, -1.0f);
  SceneGraphConfig config;
  config.min_overlap = 1.0f;  // association never succeeds: every view makes a node
  config.min_score = 1.0f;
  config.association_radius_m = 1e-4f;
  config.merge_every_steps = 0;
  SceneGraph graph(config);
  graph.integrate(renderer.view(test::camera_at(Vec3f(0.5f, 1.5f, 1.0f), chair, -30.0)), 0);
  graph.integrate(renderer.view(test::camera_at(Vec3f(-1.0f, 1.5f, 0.2f), chair, -30.0)), 1);
  graph.integrate(renderer.view(test::camera_at(Vec3f(2.0f, 1.5f, 0.0f), chair, -30.0)), 2);
  REQUIRE(of_category(graph, "chair").size() == 3);
  const ObjectId first = graph.nodes()[0].id, second = graph.nodes()[1].id, third = graph.nodes()[2].id;
  CHECK_FALSE(graph.merged_into(first).has_value());

  CHECK(graph.merge_duplicates() == 2);
  REQUIRE(graph.nodes().size() == 1);
  const ObjectNode& node = graph.nodes()[0];
  CHECK(node.id == first);  // the older id survives
  CHECK(node.observations == 3);
  CHECK(node.first_seen_step == 0);
  CHECK(node.last_seen_step == 2);
  CHECK(graph.merged_into(second) == std::optional<ObjectId>(first));
  CHECK(graph.merged_into(third) == std::optional<ObjectId>(first));
  CHECK_FALSE(graph.merged_into(first).has_value());
  CHECK(graph.find(second) == nullptr);
  CHECK((node.center() - chair).norm() < 0.15f);
  CHECK(graph.merge_duplicates() == 0);
}

TEST_CASE("integrate merges duplicates every merge period", "[mapping]") {
  test::ViewRenderer renderer(chair_room({Vec2f(0.5f, -1.0f)}), test::quiet_detector_config());
  const Vec3f chair(0.5f, 0.45f, -1.0f);
  SceneGraphConfig config;
  config.min_overlap = 1.0f;
  config.min_score = 1.0f;
  config.association_radius_m = 1e-4f;
  config.merge_every_steps = 3;
  SceneGraph graph(config);
  graph.integrate(renderer.view(test::camera_at(Vec3f(0.5f, 1.5f, 1.0f), chair, -30.0)), 1);
  graph.integrate(renderer.view(test::camera_at(Vec3f(-1.0f, 1.5f, 0.2f), chair, -30.0)), 2);
  CHECK(graph.nodes().size() == 2);  // steps 1 and 2: no merge yet
  graph.integrate(renderer.view(test::camera_at(Vec3f(2.0f, 1.5f, 0.0f), chair, -30.0)), 3);
  CHECK(graph.nodes().size() == 1);  // step 3 merges
}

TEST_CASE("edges join nodes within 3.5 m and none beyond", "[mapping]") {
  SceneGraph graph;
  // patches 2 m in front of cameras at x = 0, 3.4, 7.0 and 0 (10 m deeper)
  graph.integrate(test::patch_view(Vec3f(0.0f, 1.0f, 2.0f), 0.0, 2.0f, "box"), 0);
  graph.integrate(test::patch_view(Vec3f(3.4f, 1.0f, 2.0f), 0.0, 2.0f, "lamp", {30, 30, 220}), 0);
  graph.integrate(test::patch_view(Vec3f(7.0f, 1.0f, 2.0f), 0.0, 2.0f, "box"), 0);
  graph.integrate(test::patch_view(Vec3f(0.0f, 1.0f, -8.0f), 0.0, 2.0f, "box"), 0);
  REQUIRE(graph.nodes().size() == 4);
  const ObjectId a = graph.nodes()[0].id, b = graph.nodes()[1].id, c = graph.nodes()[2].id, d = graph.nodes()[3].id;
  CHECK((graph.nodes()[1].center() - graph.nodes()[0].center()).norm() == Approx(3.4f).margin(0.01));
  CHECK(graph.neighbours(a) == std::vector<ObjectId>{b});
  CHECK(graph.neighbours(b) == std::vector<ObjectId>{a});  // c is 3.6 m away
  CHECK(graph.neighbours(c).empty());
  CHECK(graph.neighbours(d).empty());
  CHECK(graph.neighbours(ObjectId{42}).empty());
  CHECK(graph.edges() == std::vector<std::pair<ObjectId, ObjectId>>{{a, b}});
}

TEST_CASE("the same views give the same graph", "[mapping]") {
  test::ViewRenderer renderer(chair_room({Vec2f(-1.0f, -1.5f), Vec2f(1.2f, -2.0f)}), {});
  std::vector<View> views;
  for (int k = 0; k < 7; ++k) {
    Camera camera = test::camera_at(Vec3f(0.0f, 1.5f, 1.0f), Vec3f(0.0f, 0.0f, -2.0f), -30.0);
    camera.pose.yaw_deg += 40.0 * (k - 3);
    views.push_back(renderer.view(camera, perception::NoiseKey{7, 0, 0, static_cast<std::uint32_t>(k)}));
  }
  SceneGraph one, two;
  for (const View& v : views) one.integrate(v, 0);
  for (const View& v : views) two.integrate(v, 0);
  REQUIRE(one.nodes().size() == two.nodes().size());
  for (size_t i = 0; i < one.nodes().size(); ++i) {
    CHECK(one.nodes()[i].id == two.nodes()[i].id);
    CHECK(one.nodes()[i].category == two.nodes()[i].category);
    CHECK(one.nodes()[i].box.min_m == two.nodes()[i].box.min_m);
  }
  CHECK(of_category(one, "chair").size() >= 1);
}

TEST_CASE("low-confidence and tiny detections make no node", "[mapping]") {
  SceneGraph graph;
  View view = test::patch_view(Vec3f(0.0f, 1.0f, 2.0f), 0.0, 2.0f, "box");
  view.detections[0].confidence = 0.1f;
  graph.integrate(view, 0);
  CHECK(graph.nodes().empty());
  // 4 x 4 pixels sampled every 2: 4 points, below min_points
  graph.integrate(test::patch_view(Vec3f(0.0f, 1.0f, 2.0f), 0.0, 2.0f, "box", {1, 2, 3}, 4), 0);
  CHECK(graph.nodes().empty());
}

TEST_CASE("scene graph config is read strictly", "[mapping]") {
  const nlohmann::json good = {{"edge_radius_m", 2.0}, {"projection", {{"stride_px", 3}}}};
  const SceneGraphConfig c = read_scene_graph_config(JsonFields(good, "map.json"));
  CHECK(c.edge_radius_m == 2.0f);
  CHECK(c.projection.stride_px == 3);
  const nlohmann::json typo = {{"edge_radius", 2.0}};
  CHECK_THROWS_WITH(read_scene_graph_config(JsonFields(typo, "map.json")),
                    Catch::Contains("map.json: edge_radius: unknown field"));
  const nlohmann::json nested = {{"projection", {{"strides", 3}}}};
  CHECK_THROWS_WITH(read_scene_graph_config(JsonFields(nested, "map.json")),
                    Catch::Contains("map.json: projection.strides: unknown field"));
  const nlohmann::json bad = {{"min_overlap", 2.0}};
  CHECK_THROWS_WITH(read_scene_graph_config(JsonFields(bad, "map.json")),
                    Catch::Contains("map.json: min_overlap = 2: must be in [0, 1]"));
}

}  // namespace stegnav::mapping
