#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>

#include "eval/eval_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/eval/subtask_result.hpp"

namespace stegnav::test {

TEST_CASE("subtask result: JSON round trip keeps every field", "[eval]") {
  eval::SubtaskResult r = make_subtask("scene-a", "17", 2, dataset::Modality::image, false, 3.25, 7.5,
                                       eval::ErrorCategory::same_category_instance_confusion);
  r.crashed = true;
  r.vlm_fallbacks = 2;
  r.repeated_target = true;
  const eval::SubtaskResult back = eval::subtask_result_from_json(nlohmann::json::parse(eval::to_json(r).dump()));
  CHECK(back.record.scene_id == "scene-a");
  CHECK(back.record.episode_id.str() == "17");
  CHECK(back.record.subtask_index == 2);
  CHECK(back.record.modality == dataset::Modality::image);
  CHECK(back.record.d0_m == 3.25);
  CHECK(back.record.path_length_m == 7.5);
  CHECK(back.record.stop_distance_m == 3.0);
  CHECK(back.record.steps == r.record.steps);
  CHECK(back.record.called_stop);
  CHECK(back.category == "chair");
  CHECK_FALSE(back.success);
  CHECK(back.spl == 0.0);
  CHECK(back.high_level_steps == 3);
  CHECK(back.vlm_calls == 4);
  CHECK(back.tokens() == 1050);
  CHECK(back.vlm_retries == 1);
  CHECK(back.vlm_fallbacks == 2);
  CHECK(back.wall_seconds == 1.5);
  CHECK(back.error_category == eval::ErrorCategory::same_category_instance_confusion);
  CHECK(back.failure_reason == "target never observed");
  CHECK(back.crashed);
  CHECK(back.repeated_target);
  // lines of runs before repeated_target was recorded still read
  nlohmann::json old = eval::to_json(r);
  old.erase("repeated_target");
  CHECK_FALSE(eval::subtask_result_from_json(old).repeated_target);
}

TEST_CASE("subtask result: the line has the issue's keys and no others", "[eval]") {
  const nlohmann::json j = eval::to_json(make_subtask("s", "e", 0, dataset::Modality::object, true, 2.0, 2.5));
  std::set<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.insert(it.key());
  const std::set<std::string> required = {"scene", "episode", "index", "modality", "category", "success", "spl",
                                          "d0", "path_length", "actions", "steps", "vlm_calls", "tokens",
                                          "error_category", "failure_reason"};
  for (const std::string& key : required) CHECK(keys.count(key) == 1);
  const std::set<std::string> expected = {"scene", "episode", "index", "modality", "category", "success", "spl",
                                          "d0", "path_length", "stop_distance", "actions", "steps", "called_stop",
                                          "vlm_calls", "prompt_tokens", "completion_tokens", "tokens",
                                          "vlm_retries", "vlm_fallbacks", "wall_seconds", "error_category",
                                          "failure_reason", "crashed", "repeated_target"};
  CHECK(keys == expected);
  CHECK(j.at("modality") == "object");
  CHECK(j.at("error_category") == "none");
  CHECK(j.at("spl") == Approx(0.8));
}

TEST_CASE("subtask result: an unreachable stop is null and reads back as infinity", "[eval]") {
  eval::SubtaskResult r = make_subtask("s", "e", 0, dataset::Modality::object, false, 2.0, 2.5);
  r.record.stop_distance_m = std::numeric_limits<double>::infinity();
  const nlohmann::json j = eval::to_json(r);
  CHECK(j.at("stop_distance").is_null());
  CHECK(std::isinf(eval::subtask_result_from_json(j).record.stop_distance_m));
}

TEST_CASE("subtask result: missing, bad and unknown keys are errors naming the key", "[eval]") {
  const nlohmann::json good = eval::to_json(make_subtask("s", "e", 0, dataset::Modality::object, true, 2.0, 2.5));
  nlohmann::json j = good;
  j.erase("d0");
  CHECK_THROWS_WITH(eval::subtask_result_from_json(j), Catch::Contains("d0: missing"));
  j = good;
  j["modality"] = "smell";
  CHECK_THROWS_WITH(eval::subtask_result_from_json(j), Catch::Contains("modality = \"smell\""));
  j = good;
  j["error_category"] = "bad_luck";
  CHECK_THROWS_WITH(eval::subtask_result_from_json(j), Catch::Contains("error_category = \"bad_luck\""));
  j = good;
  j["tokens"] = 5;
  CHECK_THROWS_WITH(eval::subtask_result_from_json(j), Catch::Contains("must equal prompt_tokens + completion_tokens"));
  j = good;
  j["colour"] = "red";
  CHECK_THROWS_WITH(eval::subtask_result_from_json(j), Catch::Contains("colour: unknown field"));
  j = good;
  j["success"] = "yes";
  CHECK_THROWS_WITH(eval::subtask_result_from_json(j), Catch::Contains("success: expected a boolean"));
}

TEST_CASE("subtask result: category names and the paper's labels", "[eval]") {
  CHECK(eval::display_name(eval::ErrorCategory::inefficient_exploration) == "Inefficient exploration");
  CHECK(eval::display_name(eval::ErrorCategory::memory_recall_failure) == "Memory recall failure");
  CHECK(eval::display_name(eval::ErrorCategory::target_grounding_failure) == "Target grounding failure");
  CHECK(eval::display_name(eval::ErrorCategory::execution_or_stopping_failure) == "Execution or stopping failure");
  CHECK(eval::display_name(eval::ErrorCategory::same_category_instance_confusion) ==
        "Same-category instance confusion");
  for (eval::ErrorCategory category : eval::kErrorCategories) {
    CHECK(eval::parse_error_category(eval::to_string(category)) == category);
  }
  CHECK(eval::parse_error_category("none") == eval::ErrorCategory::none);
  CHECK_FALSE(eval::parse_error_category("Inefficient exploration").has_value());
}

}  // namespace stegnav::test
