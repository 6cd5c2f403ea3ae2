#include "stegnav/results/table_format.hpp"

#include <cstdio>

#include "stegnav/core/atomic_file.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::results {
namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string latex_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': case '%': case '$': case '#': case '_': case '{': case '}':
        out += '\\';
        out += c;
        break;
      case '~': out += "\\textasciitilde{}"; break;
      case '^': out += "\\textasciicircum{}"; break;
      case '\\': out += "\\textbackslash{}"; break;
      default: out += c;
    }
  }
  return out;
}

std::string markdown_escape(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string csv_cell(const Cell& cell) {
  if (cell.kind == Cell::Kind::check) return "yes";
  if (cell.kind == Cell::Kind::cross) return "no";
  return csv_field(cell.text);
}

std::string markdown_cell(const Cell& cell) {
  if (cell.kind == Cell::Kind::check) return "✓";
  if (cell.kind == Cell::Kind::cross) return "✗";
  const std::string text = markdown_escape(cell.text);
  return cell.bold && !text.empty() ? "**" + text + "**" : text;
}

std::string latex_cell(const Cell& cell) {
  if (cell.kind == Cell::Kind::check) return "\\cmark";
  if (cell.kind == Cell::Kind::cross) return "\\xmark";
  const std::string text = latex_escape(cell.text);
  return cell.bold ? "\\textbf{" + text + "}" : text;
}

// "Object SR" from the group above a column and the column's own label
std::vector<std::string> flat_columns(const Table& table) {
  std::vector<std::string> flat = table.columns;
  size_t column = 0;
  for (const HeaderGroup& group : table.groups) {
    for (int i = 0; i < group.span && column < flat.size(); ++i, ++column) {
      if (!group.label.empty()) flat[column] = group.label + " " + flat[column];
    }
  }
  return flat;
}

void check_shape(const Table& table) {
  int spans = 0;
  for (const HeaderGroup& group : table.groups) spans += group.span;
  STEGNAV_CHECK(table.groups.empty() || spans == static_cast<int>(table.columns.size()),
                "header groups must span every column");
  for (const std::vector<Cell>& row : table.rows) {
    STEGNAV_CHECK(row.size() == table.columns.size(), "every row needs a cell per column");
  }
}

}  // namespace

std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", 100.0 * fraction);
  return text;
}

std::string to_csv(const Table& table) {
  check_shape(table);
  std::string out = "# " + table.title + ": " + table.caption + "\n";
  const std::vector<std::string> flat = flat_columns(table);
  for (size_t i = 0; i < flat.size(); ++i) out += (i ? "," : "") + csv_field(flat[i]);
  out += "\n";
  for (const std::vector<Cell>& row : table.rows) {
    for (size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + csv_cell(row[i]);
    out += "\n";
  }
  return out;
}

std::string to_markdown(const Table& table) {
  check_shape(table);
  std::string out = "**" + table.title + ".** " + table.caption + "\n\n|";
  for (const std::string& column : flat_columns(table)) out += " " + markdown_escape(column) + " |";
  out += "\n|";
  for (size_t i = 0; i < table.columns.size(); ++i) out += i == 0 ? " --- |" : " ---: |";
  out += "\n";
  for (const std::vector<Cell>& row : table.rows) {
    out += "|";
    for (const Cell& cell : row) out += " " + markdown_cell(cell) + " |";
    out += "\n";
  }
  return out;
}

std::string to_latex(const Table& table) {
  check_shape(table);
  std::string spec = "l";
  for (size_t i = 1; i < table.columns.size(); ++i) spec += "c";
  std::string out =
      "% " + table.title + " (stegnav tables). Needs \\usepackage{booktabs} and, for the marks,\n"
      "% \\usepackage{pifont} \\newcommand{\\cmark}{\\ding{51}} \\newcommand{\\xmark}{\\ding{55}}\n"
      "\\begin{table}[t!]\n\\centering\n\\caption{" + latex_escape(table.title) + ". " +
      latex_escape(table.caption) + "}\n\\label{tab:" + table.name + "}\n\\resizebox{\\linewidth}{!}{%\n\\begin{tabular}{" +
      spec + "}\n\\toprule\n";
  if (!table.groups.empty()) {
    std::string line, rules;
    int column = 1;
    for (const HeaderGroup& group : table.groups) {
      if (column > 1) line += " & ";
      if (group.span == 1) {
        line += group.label.empty() ? "" : "\\textbf{" + latex_escape(group.label) + "}";
      } else {
        line += "\\multicolumn{" + std::to_string(group.span) + "}{c}{\\textbf{" + latex_escape(group.label) + "}}";
        rules += "\\cmidrule(lr){" + std::to_string(column) + "-" + std::to_string(column + group.span - 1) + "}";
      }
      column += group.span;
    }
    out += line + " \\\\\n" + (rules.empty() ? "" : rules + "\n");
  }
  for (size_t i = 0; i < table.columns.size(); ++i) out += (i ? " & " : "") + latex_escape(table.columns[i]);
  out += " \\\\\n\\midrule\n";
  for (size_t r = 0; r < table.rows.size(); ++r) {
    for (size_t before : table.rules_before) {
      if (before == r && r > 0) out += "\\midrule\n";
    }
    for (size_t i = 0; i < table.rows[r].size(); ++i) out += (i ? " & " : "") + latex_cell(table.rows[r][i]);
    out += " \\\\\n";
  }
  out += "\\bottomrule\n\\end{tabular}}\n\\end{table}\n";
  return out;
}

void write_table(const std::string& out_dir, const Table& table) {
  const std::pair<const char*, std::string> files[] = {
      {".csv", to_csv(table)}, {".md", to_markdown(table)}, {".tex", to_latex(table)}};
  for (const auto& [extension, text] : files) {
    write_file_atomically(out_dir + "/" + table.name + extension, text, "table");
  }
}

}  // namespace stegnav::results
