#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/json_node.hpp"

namespace stegnav {
namespace {

using nlohmann::json;

TEST_CASE("json node: every error names the file, the context and the field's path", "[core]") {
  const json value = json::parse(R"({"start": [1, "a", 3], "tasks": [["chair", "object"]], "n": 2.5})");
  const JsonNode root(value, "x.json", "episode 3: ", "");
  CHECK_THROWS_WITH(root.at("start").vec3(), "x.json: episode 3: start[1]: expected a number, got \"a\"");
  CHECK_THROWS_WITH(root.at("goals"), "x.json: episode 3: goals: missing field");
  CHECK_THROWS_WITH(root.at("tasks").element(0).element(2), "x.json: episode 3: tasks[0]: has no element 2");
  CHECK_THROWS_WITH(root.at("n").integer(), "x.json: episode 3: n: expected an integer, got 2.5");
  CHECK_FALSE(root.find("goals").has_value());
  CHECK(root.member("goals").is_null());
  CHECK(root.member("goals").path() == "goals");
  const json far = json::parse(R"([1e39, 0, 0])");
  CHECK_THROWS_WITH(JsonNode(far, "x.json", "", "p").vec3(), "x.json: p[0]: out of the range of a 32-bit float");
}

TEST_CASE("json fields: the strict object view over the same node and messages", "[core]") {
  const json value = json::parse(R"({"camera": {"hfov_deg": "wide", "extra": 1}, "n": 1.5})");
  JsonFields top(value, "run.json");
  JsonFields camera = top.object("camera");
  double hfov = 0.0;
  // the type error is the node's message for that path
  CHECK_THROWS_WITH(camera.read("hfov_deg", &hfov), "run.json: camera.hfov_deg: expected a number, got \"wide\"");
  int n = 0;
  CHECK_THROWS_WITH(top.read("n", &n), "run.json: n: expected an integer, got 1.5");
  // and what nobody asked for is an error, which a node alone ignores
  CHECK_THROWS_WITH(camera.finish(), "run.json: camera.extra: unknown field");
  CHECK_THROWS_WITH(JsonFields(json::parse("[1]"), "run.json", "vlm"), "run.json: vlm: expected an object, got [1]");
}

}  // namespace
}  // namespace stegnav
