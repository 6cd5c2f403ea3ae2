#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/results/trajectory_map.hpp"

namespace stegnav::test {
namespace {

using results::ErrorCategory;

results::SubtaskResult subtask(int index, bool success, ErrorCategory cause = ErrorCategory::none) {
  return make_subtask("val/00001-corridor/corridor.glb", "0", index, dataset::Modality::object, success, 4.0, 5.0,
                      cause);
}

// an L corridor's floor (the x arm 4 x 1 m, the z arm 1 x 3 m, 5 cm cells kept
// 0.2 m from the walls) and one "target" box near the far arm's end, id 5
results::MapScene corridor_scene() {
  results::MapScene scene;
  scene.cell_m = 0.05;
  for (int z = 4; z < 56; ++z) {
    for (int x = 4; x < 76; ++x) {
      const bool x_arm = z < 16, z_arm = x >= 64;
      if (x_arm || z_arm) scene.cells.push_back({x, z, 0.0f});
    }
  }
  Box3f box;
  box.extend(Vec3f(3.3f, 0.0f, 2.2f));
  box.extend(Vec3f(3.7f, 0.8f, 2.6f));
  scene.object_boxes[5] = box;
  return scene;
}

nlohmann::json point(float x, float z) { return {x, 0.0f, z}; }

// subtask 0 walks along the x arm; subtask 1 turns down the z arm and picks an object goal
nlohmann::json corridor_trace(const nlohmann::json& chosen_instance) {
  nlohmann::json first = {{"index", 0}, {"targets", {5}}, {"stop_reason", "budget"},
                          {"decisions", {{{"goal_kind", "frontier"}, {"goal_position", point(3.0f, 0.5f)},
                                          {"path", {point(0.5f, 0.5f), point(1.5f, 0.5f), point(3.0f, 0.5f)}}}}}};
  nlohmann::json second = {{"index", 1}, {"targets", {5}}, {"stop_reason", "detected"},
                           {"decisions", {{{"goal_kind", "object"}, {"goal_position", point(3.5f, 2.0f)},
                                           {"ground_truth_instance", chosen_instance},
                                           {"path", {point(3.5f, 1.0f), point(3.5f, 1.6f), point(3.5f, 2.0f)}}}}}};
  return {first, second};
}

struct Counts {
  size_t blue = 0, red = 0, green = 0, purple = 0, orange = 0;
};
// pixels of the map itself: below the 46 px title, above the 24 px legend (which has every colour)
Counts count_colours(const RgbImage& image) {
  Counts counts;
  for (int y = 46; y < image.height() - 24; ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const int r = image.at(x, y, 0), g = image.at(x, y, 1), b = image.at(x, y, 2);
      counts.blue += b > 180 && r < 80 && g < 110;
      counts.red += r > 180 && g < 60 && b < 60;
      counts.green += g > 140 && r < 80 && b < 80;
      counts.purple += r > 120 && r < 180 && g < 70 && b > 130 && b < 190;
      counts.orange += r > 230 && g > 110 && g < 170 && b < 40;
    }
  }
  return counts;
}

}  // namespace

TEST_CASE("trajectory map: the first success and the first failure of each category are chosen", "[results]") {
  const std::vector<results::SubtaskResult> subtasks = {
      subtask(0, false, ErrorCategory::inefficient_exploration),
      subtask(1, true),
      subtask(2, false, ErrorCategory::inefficient_exploration),
      subtask(3, false, ErrorCategory::memory_recall_failure),
      subtask(4, true),
      subtask(5, false, ErrorCategory::none),  // crashed: unclassified counts as one category
      subtask(6, false, ErrorCategory::none),
      subtask(7, false, ErrorCategory::target_grounding_failure),
  };
  CHECK(results::choose_map_subtasks(subtasks, 6) == std::vector<size_t>{0, 1, 3, 5, 7});
  CHECK(results::choose_map_subtasks(subtasks, 2) == std::vector<size_t>{0, 1});
  CHECK(results::choose_map_subtasks(subtasks, 0).empty());
  CHECK(results::choose_map_subtasks({}, 6).empty());
}

TEST_CASE("trajectory map: path, start, goals and targets are drawn in their colours", "[results]") {
  const results::MapScene scene = corridor_scene();
  const RgbImage on_target = results::draw_trajectory_map(scene, corridor_trace(5), subtask(1, true));
  const RgbImage elsewhere = results::draw_trajectory_map(scene, corridor_trace(9), subtask(1, true));
  // the corridor is 4 m x 3 m at 40 px a metre, plus margins, title and legend
  CHECK(on_target.width() >= 4 * 40);
  CHECK(on_target.height() >= 3 * 40 + 46 + 24);
  CHECK(on_target.height() <= 3 * 40 + 46 + 24 + 2 * 20 + 8);
  const Counts a = count_colours(on_target), b = count_colours(elsewhere);
  CHECK(a.blue > 30);    // the path, from subtask 0's end
  CHECK(a.red > 20);     // the target's footprint and cross
  CHECK(a.green > 40);   // the start disc
  // a chosen target instance fills its square; another instance leaves it hollow
  CHECK(a.purple > b.purple + 20);
  // subtask 0 has a frontier goal, subtask 1 none
  const Counts first = count_colours(results::draw_trajectory_map(scene, corridor_trace(5), subtask(0, false)));
  CHECK(first.orange > a.orange + 20);
}

TEST_CASE("trajectory map: a subtask missing from the trace is an error naming it", "[results]") {
  const results::MapScene scene = corridor_scene();
  CHECK_THROWS_WITH(results::draw_trajectory_map(scene, corridor_trace(5), subtask(3, false)), "trace: no subtask 3");
}

}  // namespace stegnav::test
