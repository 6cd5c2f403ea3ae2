#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <set>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/results/subtask_result.hpp"

namespace stegnav::test {

TEST_CASE("subtask result: JSON round trip keeps every field", "[results]") {
  results::SubtaskResult r = make_subtask("scene-a", "17", 2, dataset::Modality::image, false, 3.25, 7.5,
                                       results::ErrorCategory::same_category_instance_confusion);
  r.crashed = true;
  r.vlm_fallbacks = 2;
  r.repeated_target = true;
  const results::SubtaskResult back = results::subtask_result_from_json(nlohmann::json::parse(results::to_json(r).dump()));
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
  CHECK(back.error_category == results::ErrorCategory::same_category_instance_confusion);
  CHECK(back.failure_reason == "target never observed");
  CHECK(back.crashed);
  CHECK(back.repeated_target);
  // lines of runs before repeated_target was recorded still read
  nlohmann::json old = results::to_json(r);
  old.erase("repeated_target");
  CHECK_FALSE(results::subtask_result_from_json(old).repeated_target);
}

TEST_CASE("subtask result: the line has the issue's keys and no others", "[results]") {
  const nlohmann::json j = results::to_json(make_subtask("s", "e", 0, dataset::Modality::object, true, 2.0, 2.5));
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

TEST_CASE("subtask result: an unreachable stop is null and reads back as infinity", "[results]") {
  results::SubtaskResult r = make_subtask("s", "e", 0, dataset::Modality::object, false, 2.0, 2.5);
  r.record.stop_distance_m = std::numeric_limits<double>::infinity();
  const nlohmann::json j = results::to_json(r);
  CHECK(j.at("stop_distance").is_null());
  CHECK(std::isinf(results::subtask_result_from_json(j).record.stop_distance_m));
}

TEST_CASE("subtask result: missing, bad and unknown keys are errors naming the key", "[results]") {
  const nlohmann::json good = results::to_json(make_subtask("s", "e", 0, dataset::Modality::object, true, 2.0, 2.5));
  nlohmann::json j = good;
  j.erase("d0");
  CHECK_THROWS_WITH(results::subtask_result_from_json(j), Catch::Contains("d0: missing"));
  j = good;
  j["modality"] = "smell";
  CHECK_THROWS_WITH(results::subtask_result_from_json(j), Catch::Contains("modality = \"smell\""));
  j = good;
  j["error_category"] = "bad_luck";
  CHECK_THROWS_WITH(results::subtask_result_from_json(j), Catch::Contains("error_category = \"bad_luck\""));
  j = good;
  j["tokens"] = 5;
  CHECK_THROWS_WITH(results::subtask_result_from_json(j), Catch::Contains("must equal prompt_tokens + completion_tokens"));
  j = good;
  j["colour"] = "red";
  CHECK_THROWS_WITH(results::subtask_result_from_json(j), Catch::Contains("colour: unknown field"));
  j = good;
  j["success"] = "yes";
  CHECK_THROWS_WITH(results::subtask_result_from_json(j), Catch::Contains("success: expected a boolean"));
}

TEST_CASE("subtask result: category names and the paper's labels", "[results]") {
  CHECK(results::display_name(results::ErrorCategory::inefficient_exploration) == "Inefficient exploration");
  CHECK(results::display_name(results::ErrorCategory::memory_recall_failure) == "Memory recall failure");
  CHECK(results::display_name(results::ErrorCategory::target_grounding_failure) == "Target grounding failure");
  CHECK(results::display_name(results::ErrorCategory::execution_or_stopping_failure) == "Execution or stopping failure");
  CHECK(results::display_name(results::ErrorCategory::same_category_instance_confusion) ==
        "Same-category instance confusion");
  for (results::ErrorCategory category : results::kErrorCategories) {
    CHECK(results::parse_error_category(results::to_string(category)) == category);
  }
  CHECK(results::parse_error_category("none") == results::ErrorCategory::none);
  CHECK_FALSE(results::parse_error_category("Inefficient exploration").has_value());
}

}  // namespace stegnav::test
