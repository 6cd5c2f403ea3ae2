#include <catch2/catch.hpp>

#include "results/result_fixtures.hpp"
#include "stegnav/results/table_format.hpp"

namespace stegnav::test {

namespace {

results::Table small_table() {
  return three_column_table("Title", "runs 50% done_here", "Scores", "Name",
                            {{results::Cell::of("a, b | c_d"), results::Cell::of("12.5"), results::Cell::mark(true)},
                             {results::Cell::of("e \"f\""), results::Cell::of("0.0"), results::Cell::mark(false)}},
                            {1});
}

}  // namespace

TEST_CASE("table format: percent has one decimal", "[results]") {
  CHECK(results::percent(0.663) == "66.3");
  CHECK(results::percent(2.0 / 3) == "66.7");
  CHECK(results::percent(0.0) == "0.0");
  CHECK(results::percent(1.0) == "100.0");
}

TEST_CASE("table format: CSV quotes, Markdown escapes pipes, LaTeX escapes specials", "[results]") {
  const results::Table t = small_table();
  CHECK(results::to_csv(t) == "# Title: runs 50% done_here\nName,Scores SR,Scores SPL\n\"a, b | c_d\",12.5,yes\n\"e \"\"f\"\"\",0.0,no\n");
  CHECK(results::to_markdown(t) ==
        "**Title.** runs 50% done_here\n\n| Name | Scores SR | Scores SPL |\n| --- | ---: | ---: |\n"
        "| a, b \\| c_d | 12.5 | ✓ |\n| e \"f\" | 0.0 | ✗ |\n");
  const std::string tex = results::to_latex(t);
  CHECK_THAT(tex, Catch::Contains("\\caption{Title. runs 50\\% done\\_here}"));
  CHECK_THAT(tex, Catch::Contains("\\begin{tabular}{lcc}\n\\toprule\n & \\multicolumn{2}{c}{\\textbf{Scores}} \\\\\n"
                                  "\\cmidrule(lr){2-3}\nName & SR & SPL \\\\\n\\midrule\n"
                                  "a, b | c\\_d & 12.5 & \\cmark \\\\\n\\midrule\ne \"f\" & 0.0 & \\xmark \\\\\n\\bottomrule"));
}

}  // namespace stegnav::test
