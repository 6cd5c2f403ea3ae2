#include "stegnav/results/report_html.hpp"

#include <cstdio>
#include <map>

#include "stegnav/results/report_assets.hpp"

namespace stegnav::results {

std::string escape_html(std::string_view text) {
  std::string out;
  out.reserve(text.size() + text.size() / 8);
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      case '\t': case '\n': case '\r': out += c; break;
      default:
        // C0 controls and DEL are not allowed in an HTML document
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
          out += "\xEF\xBF\xBD";
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string fixed_text(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, value);
  return text;
}

std::string safe_file_name(std::string_view name) {
  std::string out;
  for (const char c : name) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                      c == '_' || c == '-';
    out += keep ? c : '_';
  }
  if (out.empty() || out == "." || out == "..") out = "_" + out;
  return out;
}

namespace {

// `text` with every {{key}} replaced by its value
std::string filled(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string mark = "{{" + key + "}}";
    for (size_t at = text.find(mark); at != std::string::npos; at = text.find(mark, at + value.size())) {
      text.replace(at, mark.size(), value);
    }
  }
  return text;
}

}  // namespace

std::string page_begin(std::string_view title, std::string_view root) {
  return filled(report_template("page_begin.html"), {{"title", escape_html(title)}, {"root", escape_html(root)}});
}

std::string page_end(std::string_view root) {
  return filled(report_template("page_end.html"), {{"root", escape_html(root)}});
}

namespace {

std::string cell_html(const Cell& cell) {
  std::string text;
  switch (cell.kind) {
    case Cell::Kind::text: text = escape_html(cell.text); break;
    case Cell::Kind::check: text = "<span class=\"mark-yes\" title=\"yes\">&#10003;</span>"; break;
    case Cell::Kind::cross: text = "<span class=\"mark-no\" title=\"no\">&#10007;</span>"; break;
  }
  return cell.bold ? "<strong>" + text + "</strong>" : text;
}

bool has_group_labels(const Table& table) {
  for (const HeaderGroup& group : table.groups) {
    if (!group.label.empty()) return true;
  }
  return false;
}

}  // namespace

std::string table_html(const Table& table) {
  std::string html = "<table class=\"paper\" id=\"table-" + escape_html(safe_file_name(table.name)) + "\">\n";
  html += "<caption><strong>" + escape_html(table.title) + ".</strong> " + escape_html(table.caption) +
          "</caption>\n<thead>\n";
  if (has_group_labels(table)) {
    html += "<tr class=\"groups\">";
    for (const HeaderGroup& group : table.groups) {
      html += "<th scope=\"colgroup\" colspan=\"" + std::to_string(group.span) + "\">" + escape_html(group.label) +
              "</th>";
    }
    html += "</tr>\n";
  }
  html += "<tr>";
  for (const std::string& column : table.columns) html += "<th scope=\"col\">" + escape_html(column) + "</th>";
  html += "</tr>\n</thead>\n<tbody>\n";
  for (size_t r = 0; r < table.rows.size(); ++r) {
    bool rule = false;
    for (size_t before : table.rules_before) rule |= before == r;
    html += rule ? "<tr class=\"rule\">" : "<tr>";
    for (const Cell& cell : table.rows[r]) html += "<td>" + cell_html(cell) + "</td>";
    html += "</tr>\n";
  }
  html += "</tbody>\n</table>\n";
  return html;
}

}  // namespace stegnav::results
