// `stegnav perception bench` on the shared tiny split (one generated house),
// as a user runs it: the JSON figures, the Markdown table, determinism for a
// seed, and one-line errors for bad input.
#include <catch2/catch.hpp>

#include <string>

#include <nlohmann/json.hpp>

#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

// the tiny split's scenes, made once for this file
const std::string& scenes_dir() {
  static const TempDir dir("stegnav-perception-cli");
  static const std::string scenes = [] {
    make_tiny_split(dir.root(), 1);
    return dir.root() + "/scenes";
  }();
  return scenes;
}

CommandResult bench(const std::string& options) {
  return stegnav_in_source("perception bench --scenes " + shell_quote(scenes_dir()) + " " + options);
}

nlohmann::json bench_json(const std::string& options) {
  const CommandResult result = bench("--json " + options);
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  return nlohmann::json::parse(result.stdout_text);
}

// one line on stderr naming `part`, exit 1, nothing on stdout
void check_one_line_error(const CommandResult& result, const std::string& part) {
  INFO(result.stderr_text);
  CHECK(result.exit_code == 1);
  CHECK(result.stdout_text.empty());
  CHECK(non_empty_lines(result.stderr_text).size() == 1);
  CHECK(result.stderr_text.find("stegnav perception: error: ") == 0);
  CHECK(result.stderr_text.find(part) != std::string::npos);
}

}  // namespace

TEST_CASE("perception bench cli: one JSON object with every figure, the targets beside", "[cli]") {
  const CommandResult result = bench("--json --views 20");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  CHECK(result.stderr_text.find("progress: views 20/20") != std::string::npos);
  const nlohmann::json out = nlohmann::json::parse(result.stdout_text);
  CHECK(out.at("scenes").size() == 1);
  CHECK(out.at("views") == 20);
  CHECK(out.at("sequences") == 4);  // of 5 views
  CHECK(out.at("config").at("camera").at("width_px") == 256);  // configs/default.json
  const nlohmann::json& truth = out.at("ground_truth");
  CHECK(truth.at("objects").get<long>() > 20);
  CHECK(truth.at("min_visible_px").get<double>() == Approx(16.0));
  const nlohmann::json& ap = out.at("ap");
  REQUIRE(ap.at("ap_percent").is_number());
  CHECK(ap.at("ap_percent").get<double>() >= 0.0);
  CHECK(ap.at("ap_percent").get<double>() <= ap.at("ap50_percent").get<double>());
  CHECK(ap.at("ap50_percent").get<double>() <= 100.0);
  int bucket_categories = 0;
  for (const char* bucket : {"rare", "common", "frequent"}) bucket_categories += ap.at(bucket).at("categories").get<int>();
  CHECK(bucket_categories == ap.at("categories").get<int>());
  CHECK(out.at("categories").size() == ap.at("categories").get<size_t>());
  // the simulated detector finds most objects that fill a good part of the frame
  const nlohmann::json& large = out.at("by_size").at("large");
  REQUIRE(large.at("truth").get<long>() > 0);
  CHECK(large.at("recall").get<double>() > 0.5);
  CHECK(out.at("by_size").at("all").at("truth") == truth.at("objects"));
  CHECK(out.at("labels").at("accuracy").get<double>() > 0.5);
  CHECK(out.at("false_positives").at("per_view").get<double>() >= 0.0);
  const nlohmann::json& miss = out.at("persistence").at("miss");
  CHECK(miss.at("occurrences") == truth.at("objects"));
  CHECK(miss.at("pairs").get<long>() > 0);
  CHECK(miss.at("independent_rate").is_number());
  CHECK(out.at("persistence").at("wrong_label").contains("base_rate"));
  CHECK(out.at("time").at("detector_cpu_ms_per_frame").get<double>() >= 0.0);
  CHECK(out.at("time").at("render_cpu_ms_per_frame").get<double>() > 0.0);
  CHECK(out.at("targets").at("ap_percent") == 33.4);
  CHECK(out.at("targets").at("ap_rare_percent") == 24.4);
  CHECK(out.at("targets").at("miss_persistence_min") == 0.6);
  CHECK(out.at("targets").at("source").get<std::string>().find("huggingface.co") != std::string::npos);
}

TEST_CASE("perception bench cli: the same seed gives the same figures, another seed other views", "[cli]") {
  nlohmann::json a = bench_json("--views 10 --seed 4");
  nlohmann::json b = bench_json("--views 10 --seed 4");
  nlohmann::json c = bench_json("--views 10 --seed 5");
  for (nlohmann::json* j : {&a, &b, &c}) j->erase("time");
  CHECK(a == b);
  CHECK(a.at("categories") != c.at("categories"));  // other views: other truth counts
}

TEST_CASE("perception bench cli: a Markdown table by default", "[cli]") {
  const CommandResult result = bench("--views 5");
  INFO(result.stderr_text);
  REQUIRE(result.exit_code == 0);
  for (const char* part : {"# Perception bench", "| AP@[.5:.95]", "| APr", "| miss persistence", "| small (< 32^2/640^2)",
                           "| missed |", "| wrong label |", "33.4", "24.4"}) {
    INFO(part);
    CHECK(result.stdout_text.find(part) != std::string::npos);
  }
}

TEST_CASE("perception bench cli: a missing folder, no scenes or bad --views is one line", "[cli]") {
  const TempDir empty("stegnav-perception-empty");
  check_one_line_error(stegnav_in_source("perception bench --scenes /no/such/folder"), "/no/such/folder: no such folder");
  check_one_line_error(stegnav_in_source("perception bench --scenes " + shell_quote(empty.root())), "no scenes");
  check_one_line_error(bench("--views 0"), "--views = 0: must be >= 1");
  check_one_line_error(bench("--views many"), "--views = 'many'");
  check_one_line_error(bench("--frames 3"), "--frames");
  const CommandResult help = stegnav_in_source("perception bench --help");
  CHECK(help.exit_code == 0);
  CHECK(help.stdout_text.find("usage: stegnav perception bench") == 0);
}

}  // namespace stegnav::test
