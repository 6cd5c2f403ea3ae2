#include "offline_text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>

#include "reply_text.hpp"

namespace stegnav::vlm::offline {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

std::string word_at(const std::string& text, size_t pos) {
  size_t end = pos;
  while (end < text.size() && is_word_char(text[end])) ++end;
  return text.substr(pos, end - pos);
}

std::string drop_article(std::string text) {
  text = detail::trim(text);
  for (const char* article : {"the ", "another ", "a ", "an "}) {
    if (text.rfind(article, 0) == 0) return detail::trim(text.substr(std::string(article).size()));
  }
  return text;
}

// The earliest category of `categories` named in `text` (with '_' or spaces),
// the longest at the same place; "" when none.
std::string first_category_in(const std::string& text, const std::set<std::string>& categories) {
  std::string best;
  size_t best_pos = std::string::npos;
  for (const std::string& category : categories) {
    for (const std::string& spelling : {category, normal_room(category)}) {
      size_t pos = text.find(spelling);
      while (pos != std::string::npos) {
        const bool starts = pos == 0 || !is_word_char(text[pos - 1]);
        const size_t end = pos + spelling.size();
        // a plural ("chairs") still names the category
        const bool ends = end >= text.size() || !is_word_char(text[end]) ||
                          (text[end] == 's' && (end + 1 >= text.size() || !is_word_char(text[end + 1])));
        if (starts && ends) break;
        pos = text.find(spelling, pos + 1);
      }
      if (pos == std::string::npos) continue;
      if (pos < best_pos || (pos == best_pos && category.size() > best.size())) {
        best = category;
        best_pos = pos;
      }
    }
  }
  return best;
}

}  // namespace stegnav::vlm::offline

namespace stegnav::vlm {

bool names_category(std::string_view text, const std::string& category) {
  return !offline::first_category_in(detail::lower(text), {offline::normal_category(category)}).empty();
}

}  // namespace stegnav::vlm

namespace stegnav::vlm::offline {

std::string normal_category(std::string_view text) {
  std::string out = detail::lower(detail::trim(text));
  std::replace(out.begin(), out.end(), ' ', '_');
  return out;
}

bool same_thing(const std::string& a, const std::string& b) {
  if (a == b) return true;
  const auto head = [](const std::string& s) { return s.substr(s.rfind('_') + 1); };
  const bool a_plain = a.find('_') == std::string::npos, b_plain = b.find('_') == std::string::npos;
  return (a_plain && head(b) == a) || (b_plain && head(a) == b);
}

std::string normal_room(std::string_view text) {
  std::string out = detail::lower(detail::trim(text));
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

bool unknown_room(const std::string& normal) {
  return normal.empty() || normal == "unknown" || normal.rfind("room ", 0) == 0 || normal == "none";
}

std::vector<std::string> split_fields(std::string_view text) {
  std::vector<std::string> fields;
  int depth = 0;
  bool quoted = false;
  size_t start = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    if (c == '(' || c == '[') ++depth;
    if ((c == ')' || c == ']') && depth > 0) --depth;
    if (c == ',' && depth == 0) {
      fields.push_back(detail::trim(text.substr(start, i - start)));
      start = i + 1;
    }
  }
  fields.push_back(detail::trim(text.substr(start)));
  return fields;
}

std::optional<std::string> after(std::string_view text, std::string_view prefix) {
  if (text.substr(0, prefix.size()) != prefix) return std::nullopt;
  return detail::trim(text.substr(prefix.size()));
}

std::optional<int> leading_id(std::string_view text, std::string* rest) {
  size_t end = 0;
  while (end < text.size() && std::isdigit(static_cast<unsigned char>(text[end])) != 0) ++end;
  const std::optional<int> id = detail::parse_id(text.substr(0, end));
  if (id && rest != nullptr) {
    std::string_view tail = text.substr(end);
    if (!tail.empty() && tail.front() == ':') tail.remove_prefix(1);
    *rest = detail::trim(tail);
  }
  return id;
}

std::optional<double> first_number(std::string_view text) {
  const std::string s(text);
  for (size_t i = 0; i < s.size(); ++i) {
    const bool starts = std::isdigit(static_cast<unsigned char>(s[i])) != 0 ||
                        ((s[i] == '-' || s[i] == '.') && i + 1 < s.size() &&
                         std::isdigit(static_cast<unsigned char>(s[i + 1])) != 0);
    if (!starts) continue;
    char* end = nullptr;
    const double value = std::strtod(s.c_str() + i, &end);
    if (end != s.c_str() + i) return value;
  }
  return std::nullopt;  // none, or "inf"
}

std::vector<double> numbers_in_parentheses(std::string_view text) {
  std::vector<double> values;
  const size_t open = text.find('(');
  const size_t close = text.find(')', open == std::string_view::npos ? 0 : open);
  if (open == std::string_view::npos || close == std::string_view::npos) return values;
  for (const std::string& piece : split_fields(text.substr(open + 1, close - open - 1))) {
    if (const auto v = detail::parse_number(piece)) values.push_back(*v);
  }
  return values;
}

std::vector<std::pair<int, std::string>> id_list(std::string_view text) {
  std::vector<std::pair<int, std::string>> items;
  std::string inner = detail::trim(text);
  if (!inner.empty() && inner.front() == '[') inner.erase(0, 1);
  if (!inner.empty() && inner.back() == ']') inner.pop_back();
  for (const std::string& piece : split_fields(inner)) {
    std::string rest;
    if (const auto id = leading_id(piece, &rest)) items.emplace_back(*id, normal_category(rest));
  }
  return items;
}

QuestionFacts read_question(std::string_view question, const std::set<std::string>& categories) {
  QuestionFacts facts;
  const std::string text = detail::lower(detail::trim(question));
  const size_t described = text.find("described as");
  if (described != std::string::npos) {
    facts.modality = Modality::description;
    const std::string tail(detail::trim(std::string_view(question).substr(described + 12)));
    const size_t open = tail.find('"');
    const size_t close = open == std::string::npos ? std::string::npos : tail.find('"', open + 1);
    if (close != std::string::npos) {
      facts.description = tail.substr(open + 1, close - open - 1);
    } else {
      std::string rest = tail;
      if (!rest.empty() && rest.front() == ':') rest.erase(0, 1);
      while (!rest.empty() && (rest.back() == '?' || rest.back() == '.')) rest.pop_back();
      facts.description = detail::trim(rest);
    }
  } else if (text.find("reference image") != std::string::npos) {
    facts.modality = Modality::image;
  }
  const size_t find = text.find("find the ");
  const std::string named = find == std::string::npos ? "" : word_at(text, find + 9);
  if (!named.empty() && categories.count(named) > 0) {
    facts.category = named;
  } else {
    facts.category = first_category_in(text, categories);
    if (facts.category.empty()) facts.category = named;
  }
  // a bare description as the question: "the red chair in the bedroom"
  if (find == std::string::npos && facts.modality == Modality::object && text.rfind("the ", 0) == 0 &&
      text.find(' ', 4) != std::string::npos) {
    facts.modality = Modality::description;
    facts.description = std::string(detail::trim(question));
  }
  return facts;
}

std::string fixed2(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

}  // namespace stegnav::vlm::offline
