#pragma once
// A small table model written three ways: CSV (for spreadsheets), Markdown
// (for reading) and LaTeX with booktabs (laid out as the paper's tables).
#include <string>
#include <vector>

namespace stegnav::results {

struct Cell {
  enum class Kind { text, check, cross };
  Kind kind = Kind::text;
  std::string text;  // for text cells
  bool bold = false; // LaTeX \textbf, Markdown **...**

  static Cell of(std::string text) { return {Kind::text, std::move(text), false}; }
  static Cell mark(bool on) { return {on ? Kind::check : Kind::cross, "", false}; }
};

// A header label spanning columns (LaTeX \multicolumn, Markdown "Object SR").
struct HeaderGroup {
  std::string label;  // "" for columns without a group
  int span = 1;       // columns it covers
};

struct Table {
  std::string name;                  // file stem: name.csv, name.md, name.tex
  std::string title;                 // e.g. "Main results"
  std::string caption;               // what ran: profiles, protocols, split
  std::vector<HeaderGroup> groups;   // optional upper header row; spans must add up to the columns
  std::vector<std::string> columns;  // the column labels
  std::vector<std::vector<Cell>> rows;
  std::vector<size_t> rules_before;  // row indices that get a \midrule (a separator) above them
};

// "66.3": a fraction in percent with one decimal.
std::string percent(double fraction);

std::string to_csv(const Table& table);       // first line "# <title>: <caption>", then a header line
std::string to_markdown(const Table& table);  // "**title.** caption", then a pipe table
std::string to_latex(const Table& table);     // a table environment with \caption, tabular, booktabs rules

// Writes OUT/<name>.csv, .md and .tex; throws naming the file that fails.
void write_table(const std::string& out_dir, const Table& table);

}  // namespace stegnav::results
