// The temporal axis: the two windows, anchor compatibility, and every
// branch of re-associating an anchor with the live scene graph.
#include <catch2/catch.hpp>

#include <cmath>

#include "mapping/synthetic_views.hpp"
#include "stegnav/agent/dual_window_memory.hpp"

namespace stegnav::agent {
namespace {

// a graph with one red chair node seen twice
mapping::SceneGraph one_chair() {
  mapping::SceneGraph graph;
  graph.integrate(test::patch_view(Vec3f(0, 1, 0), 0.0, 2.0f, "chair"), 0);
  graph.integrate(test::patch_view(Vec3f(0.1f, 1, 0), 0.0, 2.0f, "chair"), 1);
  REQUIRE(graph.nodes().size() == 1);
  return graph;
}

perception::AppearanceFeature blend(const perception::AppearanceFeature& a, const perception::AppearanceFeature& b,
                                    double t) {
  perception::AppearanceFeature f(a.size());
  double norm = 0.0;
  for (size_t i = 0; i < a.size(); ++i) {
    f[i] = static_cast<float>(t * a[i] + (1.0 - t) * b[i]);
    norm += f[i] * f[i];
  }
  for (float& x : f) x = static_cast<float>(x / std::sqrt(norm));
  return f;
}

EventAnchor anchor_for(const mapping::ObjectNode& node, std::uint32_t id) {
  EventAnchor a;
  a.node = static_cast<mapping::ObjectId>(id);
  a.category = node.category;
  a.terminal_feature = node.feature;
  return a;
}

}  // namespace

TEST_CASE("memory: the short-term window keeps the latest decisions and knows where it went", "[agent]") {
  ShortTermWindow window(20);
  for (int i = 0; i < 25; ++i) {
    ShortTermEvent e;
    e.target_id = i;
    e.to_xz = Vec2f(static_cast<float>(i), 0.0f);
    window.append(e);
  }
  REQUIRE(window.events().size() == 20);
  CHECK(window.events().front().target_id == 5);  // the oldest five dropped
  CHECK(window.events().back().target_id == 24);
  CHECK(window.visited(Vec2f(10.2f, 0.3f), 1.0));
  CHECK_FALSE(window.visited(Vec2f(2.0f, 0.0f), 0.5));  // dropped with its event
  CHECK_FALSE(window.visited(Vec2f(10.0f, 5.0f), 1.0));
  window.clear();
  CHECK(window.events().empty());
}

TEST_CASE("memory: the long-term window holds at most W_lt anchors", "[agent]") {
  LongTermWindow window(8);
  for (int i = 0; i < 10; ++i) {
    EventAnchor a;
    a.category = "c" + std::to_string(i);
    window.add(a);
  }
  REQUIRE(window.anchors().size() == 8);
  CHECK(window.anchors().front().category == "c2");
}

TEST_CASE("memory: an object-query anchor never validates an instance query", "[agent]") {
  EventAnchor a;
  a.category = "chair";
  a.modality = QueryModality::object;
  Query q;
  q.category = "chair";
  CHECK(anchor_compatible(a, q));
  q.modality = QueryModality::image;
  CHECK_FALSE(anchor_compatible(a, q));
  q.modality = QueryModality::description;
  CHECK_FALSE(anchor_compatible(a, q));
  a.modality = QueryModality::description;
  CHECK(anchor_compatible(a, q));
  q.category = "sofa";
  CHECK_FALSE(anchor_compatible(a, q));
}

TEST_CASE("memory: re-association by exact id, then by appearance", "[agent]") {
  const mapping::SceneGraph graph = one_chair();
  const mapping::ObjectNode& node = graph.nodes().front();
  int verifier_calls = 0;
  const IdentityVerifier verifier = [&](const EventAnchor&, const mapping::ObjectNode&) {
    ++verifier_calls;
    return true;
  };
  // exact id
  AnchorLink link = associate_anchor(anchor_for(node, mapping::to_int(node.id)), graph, 0.92, 0.70, verifier);
  CHECK(link.how == AnchorLink::How::exact_id);
  CHECK(link.node == node.id);
  // an unknown id with the same appearance: accepted (rho = 1)
  link = associate_anchor(anchor_for(node, 999), graph, 0.92, 0.70, verifier);
  CHECK(link.how == AnchorLink::How::appearance);
  CHECK(link.similarity == Approx(1.0));
  // a different category never matches
  EventAnchor sofa = anchor_for(node, 999);
  sofa.category = "sofa";
  CHECK(associate_anchor(sofa, graph, 0.92, 0.70, verifier).how == AnchorLink::How::none);
}

TEST_CASE("memory: low similarity rejects, the ambiguous band asks the verifier", "[agent]") {
  const mapping::SceneGraph graph = one_chair();
  const mapping::ObjectNode& node = graph.nodes().front();
  const RgbImage blue(32, 32, 0);
  RgbImage other = blue;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) other.at(x, y, 2) = 220, other.at(x, y, 1) = static_cast<std::uint8_t>(7 * x);
  }
  const perception::AppearanceFeature different = perception::compute_appearance(other);
  REQUIRE(perception::cosine_similarity(different, node.feature) <= 0.70);
  int calls = 0;
  bool answer = true;
  const IdentityVerifier verifier = [&](const EventAnchor&, const mapping::ObjectNode&) {
    ++calls;
    return answer;
  };
  EventAnchor far = anchor_for(node, 999);
  far.terminal_feature = different;
  CHECK(associate_anchor(far, graph, 0.92, 0.70, verifier).how == AnchorLink::How::none);
  CHECK(calls == 0);  // rejected without asking
  // a blend in the ambiguous band (0.70, 0.92)
  EventAnchor near = anchor_for(node, 999);
  double rho = 0.0;
  for (double t = 0.0; t <= 1.0; t += 0.01) {
    near.terminal_feature = blend(node.feature, different, t);
    rho = perception::cosine_similarity(near.terminal_feature, node.feature);
    if (rho > 0.78) break;
  }
  REQUIRE(rho > 0.70);
  REQUIRE(rho < 0.92);
  AnchorLink link = associate_anchor(near, graph, 0.92, 0.70, verifier);
  CHECK(calls == 1);
  CHECK(link.how == AnchorLink::How::verifier);
  CHECK(link.node == node.id);
  answer = false;
  link = associate_anchor(near, graph, 0.92, 0.70, verifier);
  CHECK(calls == 2);
  CHECK(link.how == AnchorLink::How::none);
  CHECK_FALSE(link.node.has_value());
}

TEST_CASE("memory: an anchor whose node was merged away follows the merge", "[agent]") {
  mapping::SceneGraphConfig config;
  config.association_radius_m = 0.01f;  // no association: every detection a new node
  config.merge_every_steps = 0;  // merge only when asked
  config.merge_min_similarity = 0.0f;
  mapping::SceneGraph graph(config);
  graph.integrate(test::patch_view(Vec3f(0, 1, 0), 0.0, 2.0f, "chair"), 0);
  graph.integrate(test::patch_view(Vec3f(0.05f, 1, 0), 0.0, 2.0f, "chair"), 1);
  REQUIRE(graph.nodes().size() == 2);
  const mapping::ObjectId younger = graph.nodes().back().id;
  REQUIRE(graph.merge_duplicates() == 1);
  REQUIRE(graph.find(younger) == nullptr);
  EventAnchor a = anchor_for(graph.nodes().front(), mapping::to_int(younger));
  const AnchorLink link = associate_anchor(a, graph, 0.92, 0.70, {});
  CHECK(link.how == AnchorLink::How::merged_id);
  CHECK(link.node == graph.nodes().front().id);
}

}  // namespace stegnav::agent
