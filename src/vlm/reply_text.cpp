#include "reply_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace stegnav::vlm::detail {
namespace {

bool is_space(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool is_wrapper(char c) { return c == '*' || c == '_' || c == '`' || c == '"'; }

}  // namespace

std::string trim(std::string_view text) {
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && is_space(text[begin])) ++begin;
  while (end > begin && is_space(text[end - 1])) --end;
  return std::string(text.substr(begin, end - begin));
}

std::vector<std::string> non_empty_lines(std::string_view text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = std::min(text.find('\n', start), text.size());
    std::string line = trim(text.substr(start, end - start));
    if (!line.empty()) lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::string strip_bullet(std::string_view line) {
  std::string text = trim(line);
  // "- x" or "* x" (a '*' glued to the text is emphasis instead)
  if (text.size() >= 2 && (text[0] == '-' || text[0] == '*') && is_space(text[1])) {
    text = trim(text.substr(1));
  }
  return text;
}

std::string strip_decoration(std::string_view line) {
  const std::string text = strip_bullet(line);
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && is_wrapper(text[begin])) ++begin;
  while (end > begin && is_wrapper(text[end - 1])) --end;
  // a trailing full stop may sit inside or outside the emphasis
  if (end > begin && text[end - 1] == '.') --end;
  while (end > begin && is_wrapper(text[end - 1])) --end;
  return trim(std::string_view(text).substr(begin, end - begin));
}

std::optional<int> parse_id(std::string_view token) {
  if (token.empty() || token.size() > 9) return std::nullopt;
  int value = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
    value = value * 10 + (c - '0');
  }
  return value;
}

std::optional<double> parse_number(std::string_view token) {
  if (token.empty()) return std::nullopt;
  const std::string text(token);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::string first_word(std::string_view text, std::string* rest) {
  const std::string trimmed = trim(text);
  size_t end = 0;
  while (end < trimmed.size() && !is_space(trimmed[end])) ++end;
  *rest = trim(std::string_view(trimmed).substr(end));
  return trimmed.substr(0, end);
}

std::string quote(std::string_view line) {
  std::string text(line.substr(0, 60));
  if (line.size() > 60) text += "...";
  return "\"" + text + "\"";
}

}  // namespace stegnav::vlm::detail
