#include <catch2/catch.hpp>

#include "offline_prompts.hpp"
#include "stegnav/vlm/output_parsers.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using namespace stegnav::vlm::offline_test;

namespace {

struct Graph {
  std::string modality = "object";
  std::vector<std::string> objects, frontiers, events, anchors, evidence;
};

std::string section(const std::vector<std::string>& lines) {
  if (lines.empty()) return "(none)\n";
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

VlmRequest navigation(const Graph& g, const std::string& question,
                      std::vector<std::pair<std::string, RgbImage>> images = {}, const RgbImage* reference = nullptr) {
  Fill fill;
  fill.fields["<B>"] = "50";
  fill.fields["<QUESTION>"] = question;
  fill.fields["<SERIALIZED_EVENT_GRAPH>"] =
      "Query Event: target chair, modality " + g.modality + "\n" +
      "Agent Node: position (1.23, -4.50), heading 90 deg, step 3 of 50\nObject Nodes:\n" + section(g.objects) +
      "Frontier Nodes:\n" + section(g.frontiers) + "Object Relations:\n(none)\nRecent Events:\n" +
      section(g.events) + "Historical Anchors:\n" + section(g.anchors) + "Visual Evidence:\n" + section(g.evidence);
  if (reference != nullptr) fill.images["<REFERENCE_IMAGE>"] = *reference;
  fill.lists["<ORDERED_IMAGE_LIST>"] = std::move(images);
  return fill_prompt("navigation", PromptKind::navigation, fill);
}

const NavigationIds kNavigationIds{{7, 12, 13, 30, 31}, {3, 4, 5}, {1, 2}};

NavigationChoice ask(const VlmRequest& request, std::uint64_t seed = 0) {
  OfflineReasoner reasoner(test_config(seed));
  return parse_navigation_choice(reasoner.complete(request).text, kNavigationIds);
}

const std::vector<std::string> kFrontiers = {
    "Frontier 3: position (2.10, -5.00), reachable yes, path cost 4.20 m, gain 6.30 m2, visited no, anchors [7 bed], image 2",
    "Frontier 4: position (0.10, 1.00), reachable yes, path cost 2.00 m, gain 2.00 m2, visited no, anchors []",
    "Frontier 5: position (9.00, 9.00), reachable no, path cost inf, gain 20.00 m2, visited no, anchors []"};

}  // namespace

TEST_CASE("navigation goes to a relevant reachable target object", "[vlm][offline]") {
  Graph g;
  g.modality = "description";
  g.objects = {
      "Object 7: bed, room bedroom, position (1.00, -3.00, 0.30), reachable yes, path cost 3.00 m",
      "Object 12: chair, room bedroom, position (1.20, -3.10, 0.45), relevance 0.87, description \"red chair, by the bed\", reachable yes, path cost 3.40 m",
      "Object 13: chair, room kitchen, position (5.20, 1.10, 0.45), relevance 0.20, description \"blue chair\", reachable yes, path cost 1.40 m"};
  g.frontiers = kFrontiers;
  const NavigationChoice choice =
      ask(navigation(g, "Can you find the chair exactly described as: \"the red chair in the bedroom\"?"));
  CHECK(choice.target == NavigationChoice::Target::object);
  CHECK(choice.id == 12);
}

TEST_CASE("navigation explores the best reachable frontier without a target object", "[vlm][offline]") {
  Graph g;
  g.objects = {"Object 7: bed, room bedroom, position (1.00, -3.00, 0.30), reachable yes, path cost 3.00 m",
               "Object 13: chair, room kitchen, position (5.20, 1.10, 0.45), reachable no, path cost inf"};
  g.frontiers = kFrontiers;
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const NavigationChoice choice = ask(navigation(g, "Can you find the chair?"), seed);
    CHECK(choice.target == NavigationChoice::Target::frontier);
    CHECK(choice.id == 3);  // the largest gain; 5 is unreachable, chair 13 too
  }
  // a frontier just reached is left for the other one
  g.events = {"Event 1: Frontier 3, from (0.00, 0.00) to (2.10, -5.00), travelled 5.60 m, regions [bedroom], outcome reached"};
  const NavigationChoice next = ask(navigation(g, "Can you find the chair?"));
  CHECK(next.target == NavigationChoice::Target::frontier);
  CHECK(next.id == 4);
}

TEST_CASE("navigation follows a live historical anchor of the target", "[vlm][offline]") {
  Graph g;
  g.objects = {"Object 30: chair, room office, position (8.00, 1.00, 0.45), reachable yes, path cost 9.00 m",
               "Object 31: chair, room kitchen, position (2.00, 1.00, 0.45), reachable yes, path cost 2.00 m"};
  g.frontiers = kFrontiers;
  CHECK(ask(navigation(g, "Can you find the chair?")).id == 31);  // the nearer one
  g.anchors = {"Anchor 1: chair, modality object, query \"Can you find the chair?\", room office, node 30"};
  const NavigationChoice choice = ask(navigation(g, "Can you find the chair?"));
  CHECK(choice.target == NavigationChoice::Target::object);
  CHECK(choice.id == 30);
}

TEST_CASE("navigation chooses an earlier view that shows the image goal", "[vlm][offline]") {
  Graph g;
  g.modality = "image";
  g.objects = {"Object 7: bed, room bedroom, position (1.00, -3.00, 0.30), reachable yes, path cost 3.00 m"};
  g.frontiers = kFrontiers;
  g.evidence = {"Image 1: step 3 view 0", "Image 2: frontier 3"};
  const RgbImage reference = solid(64, kRed);
  const std::vector<std::pair<std::string, RgbImage>> images = {
      {"Image 1: step 3 view 0", solid(64, kRed)},
      {"Image 2: frontier 3", solid(64, kBlue)}};
  const NavigationChoice choice =
      ask(navigation(g, "Can you find the chair shown in the reference image?", images, &reference));
  CHECK(choice.target == NavigationChoice::Target::image);
  CHECK(choice.id == 1);
  CHECK(choice.category == "chair");
  // a view unlike the reference is no reason: explore instead
  const std::vector<std::pair<std::string, RgbImage>> other = {
      {"Image 1: step 3 view 0", solid(64, kGreen)},
      {"Image 2: frontier 3", solid(64, kBlue)}};
  CHECK(ask(navigation(g, "Can you find the chair shown in the reference image?", other, &reference)).target ==
        NavigationChoice::Target::frontier);
}

TEST_CASE("navigation answers only with ids of the graph", "[vlm][offline]") {
  Graph g;
  g.objects = {"Object 13: chair, room kitchen, position (5.20, 1.10, 0.45), reachable yes, path cost 1.40 m"};
  g.frontiers = {kFrontiers[1]};
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    OfflineReasoner reasoner(test_config(seed));
    const std::string reply = reasoner.complete(navigation(g, "Can you find the chair?")).text;
    // only the ids present: object 13, frontier 4
    const NavigationChoice choice = parse_navigation_choice(reply, {{13}, {4}, {}});
    CHECK(choice.target == NavigationChoice::Target::object);
    CHECK(choice.id == 13);
  }
  Graph empty;
  OfflineReasoner reasoner(test_config());
  CHECK_THROWS_AS(parse_navigation_choice(reasoner.complete(navigation(empty, "Can you find the chair?")).text,
                                          {{}, {}, {}}),
                  ParseError);
}

TEST_CASE("navigation carries on to the frontier the last motion horizon cut short", "[vlm][offline]") {
  Graph g;
  g.frontiers = {
      "Frontier 3: position (2.10, -5.00), reachable yes, path cost 4.20 m, gain 6.30 m2, visited no, anchors []",
      "Frontier 4: position (0.10, 1.00), reachable yes, path cost 3.00 m, gain 6.00 m2, visited no, anchors []"};
  // on scores alone 4 is a little better
  NavigationChoice choice = ask(navigation(g, "Can you find the chair?"));
  CHECK(choice.target == NavigationChoice::Target::frontier);
  CHECK(choice.id == 4);
  // the latest decision was heading for 3 and its horizon ended on the way
  g.events = {"Event 1: Frontier 3, from (0.00, 0.00) to (1.00, -2.50), travelled 1.00 m, regions [hall], outcome horizon"};
  choice = ask(navigation(g, "Can you find the chair?"));
  CHECK(choice.id == 3);
  // an older event does not hold the choice: only the latest one
  g.events.push_back(
      "Event 2: Frontier 4, from (1.00, -2.50) to (0.50, 0.00), travelled 2.60 m, regions [hall], outcome reached");
  choice = ask(navigation(g, "Can you find the chair?"));
  CHECK(choice.target == NavigationChoice::Target::frontier);
  CHECK(choice.id == 3);  // 4 was just reached (recent_penalty) and nothing carries on
}

TEST_CASE("navigation picks an unreachable target object when nothing else is left", "[vlm][offline]") {
  Graph g;
  g.objects = {"Object 13: chair, room kitchen, position (5.20, 1.10, 0.45), reachable no, path cost inf",
               "Object 12: chair, room bedroom, position (1.20, -3.10, 0.45), reachable no, path cost inf"};
  const NavigationChoice choice = ask(navigation(g, "Can you find the chair?"));
  CHECK(choice.target == NavigationChoice::Target::object);
  CHECK((choice.id == 12 || choice.id == 13));
}

TEST_CASE("navigation with nothing to explore moves on from a candidate verification rejected", "[vlm][offline]") {
  Graph g;
  g.objects = {"Object 12: chair, room bedroom, position (1.20, -3.10, 0.45), reachable yes, path cost 0.40 m",
               "Object 13: chair, room kitchen, position (5.20, 1.10, 0.45), reachable yes, path cost 6.00 m"};
  const std::string rejected_12 =
      "Event 1: Object 12, from (1.23, -4.50) to (1.20, -3.50), travelled 1.00 m, regions [bedroom], outcome rejected";
  const std::string rejected_13 =
      "Event 2: Object 13, from (1.20, -3.50) to (5.00, 0.50), travelled 6.20 m, regions [kitchen], outcome rejected";
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    // no frontier: the nearer chair first
    g.events = {};
    CHECK(ask(navigation(g, "Can you find the chair?"), seed).id == 12);
    // 12 rejected: the other chair, though farther, rather than 12 again
    g.events = {rejected_12};
    CHECK(ask(navigation(g, "Can you find the chair?"), seed).id == 13);
    // both rejected once: back to the nearer one
    g.events = {rejected_12, rejected_13};
    CHECK(ask(navigation(g, "Can you find the chair?"), seed).id == 12);
    // 12 rejected twice, 13 once: 13
    g.events = {rejected_12, rejected_13,
                "Event 3: Object 12, from (5.00, 0.50) to (1.20, -3.50), travelled 6.20 m, regions [bedroom], outcome rejected"};
    CHECK(ask(navigation(g, "Can you find the chair?"), seed).id == 13);
  }
  // a frontier, when there is one, still comes before the rejected candidate
  g.objects.pop_back();
  g.events = {rejected_12};
  g.frontiers = kFrontiers;
  const NavigationChoice explore = ask(navigation(g, "Can you find the chair?"));
  CHECK(explore.target == NavigationChoice::Target::frontier);
  CHECK(explore.id == 3);
}

TEST_CASE("navigation keeps heading for an object a committed event is still on its way to", "[vlm][offline]") {
  // the commitment to chair 12 ran out of motion segments on the way: it is
  // progress, not a visit, so 12 keeps its full relevance over the nearer,
  // weaker 13 and a frontier
  Graph g;
  g.modality = "description";
  g.objects = {
      "Object 12: chair, room bedroom, position (9.20, -3.10, 0.45), relevance 0.95, description \"red chair\", reachable yes, path cost 9.00 m",
      "Object 13: chair, room kitchen, position (2.20, 1.10, 0.45), relevance 0.60, description \"blue chair\", reachable yes, path cost 1.50 m"};
  g.frontiers = kFrontiers;
  const std::string question = "Can you find the chair exactly described as: \"the red chair\"?";
  g.events = {"Event 1: Object 12, from (0.00, 0.00) to (1.20, -0.50), travelled 3.00 m, regions [hall], outcome committed"};
  for (std::uint64_t seed = 0; seed < 5; ++seed) {
    const NavigationChoice choice = ask(navigation(g, question), seed);
    CHECK(choice.target == NavigationChoice::Target::object);
    CHECK(choice.id == 12);
  }
  // rejected there instead: 12 no longer qualifies and the other chair does
  g.events = {"Event 1: Object 12, from (0.00, 0.00) to (9.00, -3.00), travelled 9.50 m, regions [bedroom], outcome rejected"};
  CHECK(ask(navigation(g, question)).id == 13);
}
