// stegnav report on hand-made run folders: escaping, one table row per
// subtask line with the filter attributes, a subtask page from a hand-written
// trace (escaped prompt and reply, copied image, ground truth), a run without
// traces, and the one-line errors for bad input. The browser checks are
// tests/system/report_browser_test.py.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/results/report_html.hpp"
#include "stegnav/results/report_index.hpp"
#include "stegnav/results/report_run.hpp"
#include "stegnav/results/report_site.hpp"
#include "support/eval_runs.hpp"
#include "support/temp_dir.hpp"

namespace stegnav::test {
namespace {

namespace fs = std::filesystem;
using results::ErrorCategory;

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

// a run of two episodes (six subtask lines) whose split and scenes are not on disk
std::string hand_made_run(const TempDir& dir, const std::string& name = "run") {
  const std::string run = dir.path(name);
  results::Manifest manifest = make_manifest();
  manifest.episodes_dir = dir.path("no-such-split");
  manifest.scenes_dir = dir.path("no-such-scenes");
  write_run(run, manifest, make_episodes(1, 2), 3.0);
  return run;
}

results::ReportOptions no_maps() {
  results::ReportOptions options;
  options.trajectory_maps = false;
  return options;
}

}  // namespace

TEST_CASE("report: text from files is escaped for HTML", "[results]") {
  CHECK(results::escape_html("<script>alert('x') & \"y\"</script>") ==
        "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
  CHECK(results::escape_html("line 1\n\tline 2\r\n") == "line 1\n\tline 2\r\n");
  CHECK(results::escape_html(std::string("a\0b\x1b", 4)) == "a\xEF\xBF\xBD" "b\xEF\xBF\xBD");
  CHECK(results::escape_html("caf\xC3\xA9") == "caf\xC3\xA9");  // UTF-8 passes through
  CHECK(results::safe_file_name("00011-x/y z.glb") == "00011-x_y_z.glb");
  CHECK(results::safe_file_name("") == "_");
  CHECK(results::safe_file_name("..") == "_..");
}

TEST_CASE("report: a paper table becomes an HTML table with its groups and marks", "[results]") {
  const results::Table table = three_column_table("Title <1>", "caption & more", "Overall", "Method",
                                               {{results::Cell::of("a<b"), results::Cell::mark(true), results::Cell::mark(false)}},
                                               {0});
  const std::string html = results::table_html(table);
  CHECK(html.find("<caption><strong>Title &lt;1&gt;.</strong> caption &amp; more</caption>") != std::string::npos);
  CHECK(html.find("colspan=\"2\">Overall</th>") != std::string::npos);
  CHECK(html.find("<td>a&lt;b</td>") != std::string::npos);
  CHECK(html.find("&#10003;") != std::string::npos);
  CHECK(html.find("&#10007;") != std::string::npos);
  CHECK(html.find("<tr class=\"rule\">") != std::string::npos);
}

TEST_CASE("report: the index has one filterable row per subtask line and a run without traces says so", "[results]") {
  const TempDir dir;
  const std::string run = hand_made_run(dir);
  const std::string out = dir.path("site");
  const results::ReportOutput output = results::write_report({run}, out, no_maps());
  CHECK(output.runs == 1);
  CHECK(output.pages == 6);
  const std::string index = read_text(out + "/index.html");
  const std::vector<std::string> lines = non_empty_lines(read_text(run + "/subtasks.jsonl"));
  REQUIRE(lines.size() == 6);
  CHECK(count_of(index, "<tr data-scene=") == lines.size());
  // the three filters, and every row carries what they filter on
  CHECK(index.find("<select data-filter=\"modality\">") != std::string::npos);
  CHECK(index.find("<select data-filter=\"success\">") != std::string::npos);
  CHECK(index.find("<select data-filter=\"error\">") != std::string::npos);
  CHECK(count_of(index, "data-modality=\"") == lines.size());
  CHECK(count_of(index, "data-success=\"") == lines.size());
  CHECK(count_of(index, "data-error=\"") == lines.size());
  CHECK(index.find("<option value=\"inefficient_exploration\">Inefficient exploration</option>") != std::string::npos);
  CHECK(index.find("class=\"subtasks sortable\"") != std::string::npos);
  // the success and error values agree with the lines
  size_t failed_rows = 0;
  for (const std::string& line : lines) {
    const results::SubtaskResult r = results::subtask_result_from_json(nlohmann::json::parse(line));
    const std::string row = "data-episode=\"" + r.record.episode_id.str() + "\" data-index=\"" +
                            std::to_string(r.record.subtask_index) + "\" data-modality=\"" +
                            std::string(dataset::to_string(r.record.modality)) + "\" data-success=\"" +
                            (r.success ? "yes" : "no") + "\" data-error=\"" + results::report_error_key(r) + "\"";
    CHECK(index.find(row) != std::string::npos);
    failed_rows += !r.success;
  }
  CHECK(failed_rows == 2);
  // the tables across runs, their files and the assets
  CHECK(index.find("id=\"table-main_results\"") != std::string::npos);
  CHECK(index.find("id=\"table-errors\"") != std::string::npos);
  CHECK(fs::is_regular_file(out + "/tables/main_results.csv"));
  CHECK(fs::is_regular_file(out + "/tables/errors.png"));
  CHECK(fs::is_regular_file(out + "/assets/report.css"));
  CHECK(fs::is_regular_file(out + "/assets/report.js"));
  // no traces: said on the index and on each page, which still exists
  CHECK(index.find("This run has no traces/ folder") != std::string::npos);
  const std::string page = read_text(out + "/run/s0__e0_1.html");
  CHECK(page.find("This run has no traces/ folder: its decisions were not recorded.") != std::string::npos);
  CHECK(page.find("Can you find the chair?") != std::string::npos);
  CHECK(page.find("Query incomplete") != std::string::npos);  // the split is not on disk
  CHECK(page.find("href=\"../assets/report.css\"") != std::string::npos);
  CHECK(fs::is_regular_file(out + "/run/s1__e0_0.html") == false);
  CHECK(fs::is_regular_file(out + "/run/s0__e1_2.html"));
}

TEST_CASE("report: a subtask page shows its decisions, escaped prompts and replies, and copied images", "[results]") {
  const TempDir dir;
  const std::string run = hand_made_run(dir);
  fs::create_directories(run + "/traces/images");
  RgbImage image(4, 3);
  for (int y = 0; y < 3; ++y) {
    for (int x = 0; x < 4; ++x) image.at(x, y, 0) = static_cast<std::uint8_t>(60 * x);
  }
  write_rgb_png(run + "/traces/images/abc.png", image);
  write_rgb_png(run + "/traces/s0__e0_map1.png", image);
  const nlohmann::json call = {{"kind", "navigation"},
                               {"prompt", "Question: Can you find the <chair>?\n[image 1]\n"},
                               {"images", 1},
                               {"image_files", {"images/abc.png"}},
                               {"replies", {"<img src=x onerror=alert(1)> Object 7", "Object 7"}},
                               {"parsed", "Object 7"},
                               {"fell_back", false}};
  const nlohmann::json decision = {{"step", 1},          {"goal", "Object 7"},       {"goal_kind", "object"},
                                   {"outcome", "reached"}, {"travelled_m", 2.5},     {"actions", 12},
                                   {"path", {{1.0, 0.0, 2.0}, {1.25, 0.0, 2.0}}},    {"prompts", {call}},
                                   {"goal_category", "chair"}, {"goal_position", {1.5, 0.5, 2.0}},
                                   {"ground_truth_instance", 7}, {"ground_truth_category", "chair"},
                                   {"is_target", false}};
  const nlohmann::json subtasks = nlohmann::json::array(
      {{{"index", 0}, {"category", "chair"}, {"modality", "object"}, {"stop_reason", "verified"}, {"targets", {9}},
        {"decisions", nlohmann::json::array()}},
       {{"index", 1}, {"category", "chair"}, {"modality", "description"}, {"stop_reason", "budget"}, {"targets", {9}},
        {"decisions", {decision}}}});
  write_json_file(run + "/traces/s0__e0.json", {{"scene", "s0"}, {"episode", "e0"}, {"subtasks", subtasks}});

  const std::string out = dir.path("site");
  results::write_report({run}, out, no_maps());
  const std::string page = read_text(out + "/run/s0__e0_1.html");
  CHECK(page.find("id=\"decision-1\"") != std::string::npos);
  CHECK(page.find("Can you find the &lt;chair&gt;?") != std::string::npos);
  CHECK(page.find("&lt;img src=x onerror=alert(1)&gt; Object 7") != std::string::npos);
  CHECK(page.find("<img src=x") == std::string::npos);
  CHECK(page.find("instance 7 (chair)") != std::string::npos);
  CHECK(page.find("not a target") != std::string::npos);
  CHECK(page.find("src=\"images/abc.png\"") != std::string::npos);
  CHECK(page.find("src=\"images/s0__e0_map1.png\"") != std::string::npos);
  CHECK(page.find("2 positions, (1.00, 0.00, 2.00) to (1.25, 0.00, 2.00)") != std::string::npos);
  CHECK(page.find("not drawn (stegnav report --no-maps)") != std::string::npos);
  CHECK(fs::file_size(out + "/run/images/abc.png") == fs::file_size(run + "/traces/images/abc.png"));
  // the other episode has no trace file: its pages say so
  const std::string other = read_text(out + "/run/s0__e1_0.html");
  CHECK(other.find("The run&#39;s traces have no entry for this subtask.") != std::string::npos);
  // images were kept, so no note about --trace-images
  CHECK(read_text(out + "/index.html").find("kept no prompt images") == std::string::npos);
}

TEST_CASE("report: a run kept without trace images says so", "[results]") {
  const TempDir dir;
  const std::string run = hand_made_run(dir);
  fs::create_directories(run + "/traces");
  const std::string out = dir.path("site");
  const results::ReportOutput output = results::write_report({run}, out, no_maps());
  CHECK(read_text(out + "/index.html").find("This run kept no prompt images") != std::string::npos);
  CHECK_FALSE(output.warnings.empty());
}

TEST_CASE("report: several runs get one index and a folder each", "[results]") {
  const TempDir dir;
  const std::string a = hand_made_run(dir, "a");
  const std::string b = dir.path("b/run");
  fs::create_directories(dir.path("b"));
  write_run(b, make_manifest(), make_episodes(1, 1), 1.0);
  const std::string c = dir.path("c/run");  // the same folder name as b
  fs::create_directories(dir.path("c"));
  write_run(c, make_manifest(), make_episodes(1, 1), 1.0);
  const std::string out = dir.path("site");
  const results::ReportOutput output = results::write_report({a, b, c}, out, no_maps());
  CHECK(output.pages == 6 + 3 + 3);
  const std::string index = read_text(out + "/index.html");
  CHECK(count_of(index, "<tr data-scene=") == 12);
  CHECK(count_of(index, "<section class=\"run\"") == 3);
  CHECK(fs::is_directory(out + "/a"));
  CHECK(fs::is_directory(out + "/run"));
  CHECK(fs::is_directory(out + "/run_2"));
  CHECK(index.find("href=\"run_2/s0__e0_0.html\"") != std::string::npos);
}

TEST_CASE("report: a folder that is not a run, or an unwritable --out, is a one-line error", "[results]") {
  const TempDir dir;
  fs::create_directories(dir.path("empty"));
  CHECK_THROWS_WITH(results::write_report({dir.path("empty")}, dir.path("site")),
                    dir.path("empty") + ": not a run folder (no manifest.json)");
  CHECK_THROWS_WITH(results::write_report({dir.path("missing")}, dir.path("site")),
                    dir.path("missing") + ": no such run folder");
  const std::string run = hand_made_run(dir);
  std::ofstream(dir.path("file")) << "x";
  CHECK_THROWS_WITH(results::write_report({run}, dir.path("file") + "/site", no_maps()),
                    Catch::Matchers::StartsWith(dir.path("file") + "/site: cannot create"));
}

}  // namespace stegnav::test
