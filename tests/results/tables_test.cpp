#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <initializer_list>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/results/tables.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

using dataset::Modality;
using results::ErrorCategory;

std::string pct(double numerator, double denominator) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", 100.0 * numerator / denominator);
  return text;
}

results::Manifest manifest_of(const std::string& agent, const std::string& ablation, const std::string& protocol = "paper") {
  results::Manifest m = make_manifest(protocol);
  m.agent = agent;
  m.ablation = ablation;
  return m;
}

// run a: 5 subtasks, 3 successes (SPL 0.5, 1.0, 0.8)
std::vector<std::vector<results::SubtaskResult>> run_a() {
  return {{make_subtask("s0", "e0", 0, Modality::object, true, 2.0, 4.0),
           make_subtask("s0", "e0", 1, Modality::object, false, 2.0, 9.0, ErrorCategory::inefficient_exploration),
           make_subtask("s0", "e0", 2, Modality::description, true, 3.0, 3.0)},
          {make_subtask("s1", "e0", 0, Modality::image, false, 2.0, 1.0, ErrorCategory::same_category_instance_confusion),
           make_subtask("s1", "e0", 1, Modality::image, true, 2.0, 2.5)}};
}

// run b: 4 subtasks, one success (SPL 1.0)
std::vector<std::vector<results::SubtaskResult>> run_b() {
  std::vector<results::SubtaskResult> e = {
      make_subtask("s0", "e0", 0, Modality::object, true, 2.0, 2.0),
      make_subtask("s0", "e0", 1, Modality::object, false, 2.0, 3.0, ErrorCategory::memory_recall_failure),
      make_subtask("s0", "e0", 2, Modality::description, false, 2.0, 3.0, ErrorCategory::memory_recall_failure),
      make_subtask("s0", "e0", 3, Modality::image, false, 2.0, 3.0, ErrorCategory::none)};
  return {e};
}

// sweep.json listing `names`, each config's run in the folder of its name
void write_sweep_json(const std::string& sweep, std::initializer_list<const char*> names) {
  nlohmann::json configs = nlohmann::json::array();
  for (const char* name : names) {
    configs.push_back({{"name", name}, {"description", ""}, {"components", nlohmann::json::object()},
                       {"folder", name}, {"summary", nullptr}});
  }
  write_json_file(sweep + "/sweep.json", {{"settings", nlohmann::json::object()}, {"configs", configs}});
}

}  // namespace

TEST_CASE("tables: every GOAT run under both success protocols, from its own lines", "[results]") {
  const TempDir dir;
  // run a, its first success stopping 0.1 m from a view point, the others 0.5 m
  std::vector<std::vector<results::SubtaskResult>> a = run_a();
  a[0][0].record.stop_distance_m = 0.1;
  write_run(dir.path("a"), manifest_of("stegnav", "full"), a, 10.0);
  // run b evaluated under goat-official: its one success stopped 0.2 m away
  std::vector<std::vector<results::SubtaskResult>> b = run_b();
  b[0][0].record.stop_distance_m = 0.2;
  write_run(dir.path("b"), manifest_of("stegnav", "sg", "goat-official"), b, 10.0);
  const results::TablesOutput out = results::write_tables({dir.path("a"), dir.path("b")}, "", dir.path("tables"));
  const std::string md = read_text(dir.path("tables/success_protocols.md"));
  INFO(md);
  CHECK_THAT(md, Catch::Contains("| Method | Source | Ran under | Overall at 1.0 m SR | Overall at 1.0 m SPL |"));
  CHECK_THAT(md, Catch::Contains("Overall at 0.25 m SR"));
  // a at 1.0 m: 3 of 5 (SPL 0.5, 1.0, 0.8); at 0.25 m only its first (SPL 0.5): 1 of 5
  CHECK_THAT(md, Catch::Contains("| stegnav (full) | a | paper | " + pct(3, 5) + " | " + pct(2.3, 5) + " | " + pct(1, 2) +
                                 " | " + pct(0.5, 2) + " | 100.0 | 100.0 | 50.0 | 40.0 | " + pct(1, 5) + " | " +
                                 pct(0.5, 5) + " | " + pct(1, 2) + " | " + pct(0.5, 2) + " | 0.0 | 0.0 | 0.0 | 0.0 |"));
  // b: the same 1 of 4 under either (0.2 m is within both)
  CHECK_THAT(md, Catch::Contains("| stegnav (sg) | b | goat-official | " + pct(1, 4) + " | " + pct(1, 4) + " | "));
  CHECK_THAT(md, Catch::Contains("Ran under: the protocol the run was evaluated with"));
  CHECK(std::filesystem::exists(dir.path("tables/success_protocols.csv")));
  CHECK(std::filesystem::exists(dir.path("tables/success_protocols.tex")));
  CHECK_THAT(out.markdown, Catch::Contains("Both success protocols"));
}

TEST_CASE("tables: main results, errors and figures from hand-made run folders", "[results]") {
  const TempDir dir;
  write_run(dir.path("a"), manifest_of("stegnav", "full"), run_a(), 10.0);
  write_run(dir.path("b"), manifest_of("stegnav", "sg"), run_b(), 10.0);
  const results::TablesOutput out = results::write_tables({dir.path("a"), dir.path("b")}, "", dir.path("tables"));

  // main results: overall, object, language, image (SR, SPL), computed here by hand
  const std::string md = read_text(dir.path("tables/main_results.md"));
  const std::string row_a = "| stegnav (full) | a | ✓ | " + pct(3, 5) + " | " + pct(0.5 + 1.0 + 0.8, 5) + " | " +
                            pct(1, 2) + " | " + pct(0.5, 2) + " | " + pct(1, 1) + " | " + pct(1, 1) + " | " +
                            pct(1, 2) + " | " + pct(0.8, 2) + " |";
  const std::string row_b = "| stegnav (sg) | b | ✓ | " + pct(1, 4) + " | " + pct(1, 4) + " | " + pct(1, 2) + " | " +
                            pct(1, 2) + " | 0.0 | 0.0 | 0.0 | 0.0 |";
  CHECK_THAT(md, Catch::Contains(row_a));
  CHECK_THAT(md, Catch::Contains(row_b));
  CHECK_THAT(md, Catch::Contains("| STEGNav | paper (reported) | ✓ | 66.3 | 39.7 |"));
  CHECK_THAT(md, Catch::Contains("| Method | Source | Training-free | Overall SR | Overall SPL | Object SR |"));
  CHECK_THAT(md, Catch::Contains("profile paper; detector oracle-masks (ablation: true masks, errors drawn anew each view); "
                                  "protocol paper (success within 1.0 m"));

  const std::string csv = read_text(dir.path("tables/main_results.csv"));
  CHECK_THAT(csv, Catch::Contains("\nstegnav (full),a,yes,60.0,46.0,50.0,25.0,100.0,100.0,50.0,40.0\n"));
  const std::string tex = read_text(dir.path("tables/main_results.tex"));
  CHECK_THAT(tex, Catch::Contains("\\toprule"));
  CHECK_THAT(tex, Catch::Contains("\\multicolumn{2}{c}{\\textbf{Overall}}"));
  CHECK_THAT(tex, Catch::Contains("\\cmidrule(lr){4-5}"));
  CHECK_THAT(tex, Catch::Contains("stegnav (full) & a & \\cmark & 60.0 & 46.0 & 50.0 & 25.0"));
  CHECK_THAT(tex, Catch::Contains("\\bottomrule"));

  // errors: count and share of each run's failures; b has an unclassified crash
  const std::string errors = read_text(dir.path("tables/errors.md"));
  CHECK_THAT(errors, Catch::Contains("| Inefficient exploration | 1 | " + pct(1, 2) + " | 0 | 0.0 | 45 | 27 |"));
  CHECK_THAT(errors, Catch::Contains("| Memory recall failure | 0 | 0.0 | 2 | " + pct(2, 3) + " | 25 | 18 |"));
  CHECK_THAT(errors, Catch::Contains("| Same-category instance confusion | 1 | 50.0 | 0 | 0.0 | 13 | 6 |"));
  CHECK_THAT(errors, Catch::Contains("| Unclassified (crash or no analysis) | 0 | 0.0 | 1 | " + pct(1, 3) + " | -- | -- |"));
  CHECK_THAT(errors, Catch::Contains("| Total failures | 2 | 100.0 | 3 | 100.0 | 123 | 81 |"));

  // no objectnav run, no sweep: those tables are absent; both figures are PNGs
  CHECK_FALSE(std::filesystem::exists(dir.path("tables/objectnav.md")));
  CHECK_FALSE(std::filesystem::exists(dir.path("tables/ablation.md")));
  for (const char* png : {"tables/errors.png", "tables/sr_spl.png"}) {
    const std::string bytes = read_text(dir.path(png));
    REQUIRE(bytes.size() > 1000);
    CHECK(bytes.substr(1, 3) == "PNG");
  }
  CHECK(out.files.size() == 11);  // the success protocols table too
  CHECK_THAT(out.markdown, Catch::Contains(row_a));
}

TEST_CASE("tables: objectnav runs go to their own table", "[results]") {
  const TempDir dir;
  auto episodes = run_b();
  for (results::SubtaskResult& s : episodes[0]) {
    s.record.modality = Modality::object;
    if (s.success) s.record.stop_distance_m = 0.05;  // within objectnav's 0.1 m
  }
  results::Manifest m = manifest_of("stegnav", "full", "objectnav");
  m.episodes_dir = "/data/episodes/objectnav_small/";
  write_run(dir.path("on"), m, episodes, 1.0);
  results::write_tables({dir.path("on")}, "", dir.path("t"));
  const std::string md = read_text(dir.path("t/objectnav.md"));
  CHECK_THAT(md, Catch::Contains("| stegnav (full) | on | ✓ | objectnav_small | 25.0 | 25.0 |"));
  CHECK_THAT(md, Catch::Contains("| STEGNav | paper (reported) | ✓ | HM3Dv1 | 64.0 | 29.8 |"));
  CHECK_THAT(md, Catch::Contains("protocol objectnav (success within 0.1 m"));
  CHECK_FALSE(std::filesystem::exists(dir.path("t/main_results.md")));
}

TEST_CASE("tables: the ablation table orders its rows none to full", "[results]") {
  const TempDir dir;
  const std::string sweep = dir.path("sweep");
  write_run(sweep + "/full", manifest_of("stegnav", "full"), run_a(), 1.0);
  write_run(sweep + "/none", manifest_of("stegnav", "none"), run_b(), 1.0);
  write_run(sweep + "/sg", manifest_of("stegnav", "sg"), run_b(), 1.0);
  // a sweep.json listing them out of order (and sg+qig not run)
  nlohmann::json configs = nlohmann::json::array();
  for (const char* name : {"full", "sg+qig", "none", "sg"}) {
    configs.push_back({{"name", name}, {"description", ""}, {"components", nlohmann::json::object()},
                       {"folder", name}, {"summary", nullptr}});
  }
  write_json_file(sweep + "/sweep.json", {{"settings", nlohmann::json::object()}, {"configs", configs}});
  results::write_tables({}, sweep, dir.path("t"));
  const std::string md = read_text(dir.path("t/ablation.md"));
  const size_t none = md.find("| none | ✗ | ✗ | ✗ | ✗ | 50.0 | 50.0 | 0.0 | 0.0 | 0.0 | 0.0 | 25.0 | 25.0 |");
  const size_t sg = md.find("| sg | ✓ | ✗ | ✗ | ✗ |");
  const size_t full = md.find("| full | ✓ | ✓ | ✓ | ✓ | 50.0 | 25.0 | 100.0 | 100.0 | 50.0 | 40.0 | 60.0 | 46.0 |");
  REQUIRE(none != std::string::npos);
  REQUIRE(sg != std::string::npos);
  REQUIRE(full != std::string::npos);
  CHECK(none < sg);
  CHECK(sg < full);
  CHECK(md.find("| sg+qig |") == std::string::npos);
  CHECK_THAT(md, Catch::Contains("| full paper (reported) | ✓ | ✓ | ✓ | ✓ | 74.8 | 40.8 | 63.7 | 38.7 | 73.9 | 49.1 | 70.9 | 42.7 |"));
  // the error table compares the sweep's baseline (sg) with full
  const std::string errors = read_text(dir.path("t/errors.md"));
  CHECK_THAT(errors, Catch::Contains("| Category | sg (sweep) count | sg (sweep) share | full (sweep) count |"));
  const std::string tex = read_text(dir.path("t/ablation.tex"));
  CHECK_THAT(tex, Catch::Contains("\\multicolumn{4}{c}{\\textbf{Module}}"));
  CHECK_THAT(tex, Catch::Contains("sg+qig+ofg paper (reported) & \\cmark & \\cmark & \\cmark & \\xmark & 70.7"));
}

TEST_CASE("tables: the ablation rows split by first and repeated targets", "[results]") {
  const TempDir dir;
  const std::string sweep = dir.path("sweep");
  std::vector<std::vector<results::SubtaskResult>> full = run_a();
  full[0][2].repeated_target = true;  // success, SPL 1.0
  full[1][1].repeated_target = true;  // success, SPL 0.8
  write_run(sweep + "/full", manifest_of("stegnav", "full"), full, 1.0);
  write_run(sweep + "/none", manifest_of("stegnav", "none"), run_b(), 1.0);
  write_sweep_json(sweep, {"none", "full"});
  results::write_tables({}, sweep, dir.path("t"));
  const std::string md = read_text(dir.path("t/ablation_targets.md"));
  // full: first 3 (one success, SPL 0.5), repeated 2 (both, SPL 1.0 and 0.8)
  INFO(md);
  const size_t none = md.find("| none | 4 | 25.0 | 25.0 | 0 | -- | -- |");
  const size_t row = md.find("| full | 3 | 33.3 | 16.7 | 2 | 100.0 | 90.0 |");
  REQUIRE(none != std::string::npos);
  REQUIRE(row != std::string::npos);
  CHECK(none < row);
  CHECK(std::filesystem::exists(dir.path("t/ablation_targets.tex")));
}

TEST_CASE("tables: the ablation steps compared subtask by subtask", "[results]") {
  const TempDir dir;
  const std::string sweep = dir.path("sweep");
  // run b (none) and run a (full) share s0/e0 subtasks 0, 1, 2: none solves
  // 0 only, full 0 and 2 (SPL 1.0 and 0.5 against 1.0 for none's 0)
  write_run(sweep + "/full", manifest_of("stegnav", "full"), run_a(), 1.0);
  write_run(sweep + "/none", manifest_of("stegnav", "none"), run_b(), 1.0);
  write_sweep_json(sweep, {"full", "none"});
  results::write_tables({}, sweep, dir.path("t"));
  const std::string md = read_text(dir.path("t/ablation_paired.md"));
  INFO(md);
  // the paired subtasks: s0/e0/0 object (both succeed), s0/e0/1 object (both
  // fail), s0/e0/2 description (gained); full's s1 subtasks are not in none
  CHECK(md.find("| none | full | Object | 2 | 0 | 0 | 1.000 | +0.0 |") != std::string::npos);
  CHECK(md.find("| none | full | Language | 1 | 1 | 0 | 1.000 | +100.0 |") != std::string::npos);
  CHECK(md.find("| none | full | Image | 0 | 0 | 0 | -- | -- | -- | -- |") != std::string::npos);
  CHECK(md.find("| none | full | Overall | 3 | 1 | 0 | 1.000 | +33.3 |") != std::string::npos);
  CHECK(std::filesystem::exists(dir.path("t/ablation_paired.tex")));
  CHECK(std::filesystem::exists(dir.path("t/ablation_paired.csv")));
}

TEST_CASE("tables: a run without a manifest is an error naming it", "[results]") {
  const TempDir dir;
  std::filesystem::create_directories(dir.path("empty"));
  CHECK_THROWS_WITH(results::write_tables({dir.path("empty")}, "", dir.path("t")),
                    Catch::Contains(dir.path("empty") + "/manifest.json: cannot open file"));
}

}  // namespace stegnav::test
