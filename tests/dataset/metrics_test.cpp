// Success, SPL and their aggregation, as GOAT-Bench defines them.
#include <catch2/catch.hpp>

#include <limits>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/dataset/metrics.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::dataset;

SubtaskRecord record(const char* episode, Modality modality, double d0, double walked, double stop_distance) {
  SubtaskRecord r;
  r.episode_id = EpisodeId(episode);
  r.modality = modality;
  r.d0_m = d0;
  r.path_length_m = walked;
  r.stop_distance_m = stop_distance;
  r.steps = 40;
  r.called_stop = true;
  return r;
}

}  // namespace

TEST_CASE("metrics: a path twice the geodesic gives SPL 0.5", "[dataset]") {
  CHECK(spl(true, 4.0, 8.0) == Approx(0.5));
  CHECK(spl(true, 4.0, 3.0) == Approx(1.0));  // stopping early inside the radius
  CHECK(spl(false, 4.0, 4.0) == 0.0);
  const SuccessProtocol paper = success_protocol("paper");
  const SubtaskScore score = score_subtask(record("0", Modality::object, 5.0, 10.0, 0.5), paper);
  CHECK(score.success);
  CHECK(score.spl == Approx(0.5));
}

TEST_CASE("metrics: protocols differ only in their success radius and budget", "[dataset]") {
  CHECK(success_protocol("paper").success_distance_m == 1.0);
  CHECK(success_protocol("goat-official").success_distance_m == 0.25);
  CHECK(success_protocol("objectnav").success_distance_m == 0.1);
  CHECK(success_protocol("objectnav").max_steps == 500);
  CHECK_THROWS_WITH(success_protocol("strict"), Catch::Contains("\"strict\": unknown"));

  const SubtaskRecord at_half_metre = record("0", Modality::image, 5.0, 5.0, 0.5);
  CHECK(score_subtask(at_half_metre, success_protocol("paper")).success);
  CHECK_FALSE(score_subtask(at_half_metre, success_protocol("goat-official")).success);
  SubtaskRecord no_stop = record("0", Modality::image, 5.0, 5.0, 0.0);
  no_stop.called_stop = false;
  CHECK_FALSE(score_subtask(no_stop, success_protocol("paper")).success);
  SubtaskRecord too_long = record("0", Modality::image, 5.0, 5.0, 0.0);
  too_long.steps = 501;
  CHECK_FALSE(score_subtask(too_long, success_protocol("paper")).success);
  CHECK_FALSE(score_subtask(record("0", Modality::object, 5.0, 5.0, std::numeric_limits<double>::infinity()),
                            success_protocol("paper")).success);
}

TEST_CASE("metrics: subtask means, per modality, and GOAT-Bench's episode means", "[dataset]") {
  // episode a: 3 subtasks, 2 succeed (SPL 1 and 0.5); episode b: 1 subtask, fails
  const std::vector<SubtaskRecord> records = {
      record("a", Modality::object, 2.0, 2.0, 0.0),
      record("a", Modality::description, 2.0, 4.0, 0.2),
      record("a", Modality::image, 2.0, 2.0, 3.0),
      record("b", Modality::object, 2.0, 2.0, 3.0),
  };
  const MetricsSummary summary = summarise(records, success_protocol("paper"));
  CHECK(summary.episodes == 2);
  CHECK(summary.subtask_mean.count == 4);
  CHECK(summary.subtask_mean.success_rate == Approx(0.5));
  CHECK(summary.subtask_mean.spl == Approx(1.5 / 4));
  CHECK(summary.per_modality.at(Modality::object).success_rate == Approx(0.5));
  CHECK(summary.per_modality.at(Modality::description).spl == Approx(0.5));
  CHECK(summary.per_modality.at(Modality::image).success_rate == 0.0);
  CHECK(summary.episode_mean.success_rate == Approx((2.0 / 3 + 0.0) / 2));
  CHECK(summary.episode_mean.spl == Approx((1.5 / 3 + 0.0) / 2));
  const nlohmann::json json = to_json(summary);
  CHECK(json.at("protocol").at("name") == "paper");
  CHECK(json.at("episode_mean").at("definition").get<std::string>().find("GOAT-Bench") != std::string::npos);
  CHECK(json.at("per_modality").size() == 3);
}

}  // namespace stegnav::test
