#include "stegnav/scene/properties_reader.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "stegnav/core/error.hpp"

namespace stegnav::scene {
namespace {

// One logical line: physical lines joined at continuations, escapes still in.
struct LogicalLine {
  std::string text;
  int line = 0;  // first physical line (1-based)
};

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f'; }

// True when `text` is well-formed UTF-8 (any byte sequence of valid lengths).
bool is_valid_utf8(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    const int extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (extra < 0 || i + extra >= text.size()) return false;
    for (int k = 1; k <= extra; ++k) {
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return false;
    }
    i += extra + 1;
  }
  return true;
}

void append_utf8(unsigned code, std::string* out) {
  if (code < 0x80) {
    out->push_back(static_cast<char>(code));
  } else if (code < 0x800) {
    out->push_back(static_cast<char>(0xC0 | (code >> 6)));
    out->push_back(static_cast<char>(0x80 | (code & 0x3F)));
  } else {
    out->push_back(static_cast<char>(0xE0 | (code >> 12)));
    out->push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
    out->push_back(static_cast<char>(0x80 | (code & 0x3F)));
  }
}

std::string latin1_to_utf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) append_utf8(static_cast<unsigned char>(c), &out);
  return out;
}

// A line continues when it ends in an odd number of backslashes.
bool continues(const std::string& line) {
  size_t backslashes = 0;
  for (size_t i = line.size(); i > 0 && line[i - 1] == '\\'; --i) ++backslashes;
  return backslashes % 2 == 1;
}

// Splits the text into logical lines, dropping blank lines and comments.
std::vector<LogicalLine> logical_lines(const std::string& text) {
  std::vector<LogicalLine> lines;
  std::istringstream in(text);
  std::string physical;
  int number = 0;
  bool open = false;  // the previous line continues into this one
  while (std::getline(in, physical)) {
    ++number;
    if (!physical.empty() && physical.back() == '\r') physical.pop_back();
    size_t start = 0;
    while (start < physical.size() && is_blank(physical[start])) ++start;
    if (!open) {
      if (start == physical.size() || physical[start] == '#' || physical[start] == '!') continue;
      lines.push_back({"", number});
    }
    const bool next_open = continues(physical);
    lines.back().text += physical.substr(start, physical.size() - start - (next_open ? 1 : 0));
    open = next_open;
  }
  return lines;
}

// Decodes the escapes of a key or value; `where` names the line in errors.
std::string unescape(const std::string& raw, const std::string& where) {
  std::string out;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '\\' || i + 1 == raw.size()) {
      out.push_back(raw[i]);
      continue;
    }
    const char c = raw[++i];
    if (c == 'u') {
      const std::string hex = raw.substr(i + 1, 4);
      if (hex.size() != 4 || hex.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos) {
        throw Error(cat(where, ": malformed \\uXXXX escape '\\u", hex, "'"));
      }
      append_utf8(static_cast<unsigned>(std::stoul(hex, nullptr, 16)), &out);
      i += 4;
    } else {
      out.push_back(c == 't' ? '\t' : c == 'n' ? '\n' : c == 'r' ? '\r' : c == 'f' ? '\f' : c);
    }
  }
  return out;
}

// The end of the key: the first unescaped separator or blank.
size_t key_end(const std::string& text) {
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\\') {
      ++i;
    } else if (text[i] == '=' || text[i] == ':' || is_blank(text[i])) {
      return i;
    }
  }
  return text.size();
}

// The start of the value: after blanks, at most one '=' or ':', and blanks.
size_t value_start(const std::string& text, size_t i) {
  while (i < text.size() && is_blank(text[i])) ++i;
  if (i < text.size() && (text[i] == '=' || text[i] == ':')) ++i;
  while (i < text.size() && is_blank(text[i])) ++i;
  return i;
}

}  // namespace

Properties Properties::parse(const std::string& text, const std::string& source) {
  Properties properties;
  properties.source_ = source;
  const std::string utf8 = is_valid_utf8(text) ? text : latin1_to_utf8(text);
  for (const LogicalLine& line : logical_lines(utf8)) {
    const std::string where = cat(source, ":", line.line);
    const size_t end = key_end(line.text);
    const std::string key = unescape(line.text.substr(0, end), where);
    if (key.empty()) throw Error(cat(where, ": empty key in '", line.text, "'"));
    std::string value = unescape(line.text.substr(value_start(line.text, end)), where);
    auto [it, inserted] = properties.entries_.emplace(key, Entry{std::move(value), line.line});
    if (!inserted) {
      throw Error(cat(where, ": key '", key, "' given twice (first on line ", it->second.line, ")"));
    }
  }
  return properties;
}

Properties Properties::read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open file"));
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

const std::string* Properties::find(const std::string& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second.value;
}

std::string Properties::get(const std::string& key, const std::string& fallback) const {
  const std::string* value = find(key);
  return value == nullptr ? fallback : *value;
}

std::string Properties::where(const std::string& key) const {
  auto it = entries_.find(key);
  return it == entries_.end() ? source_ : cat(source_, ":", it->second.line);
}

}  // namespace stegnav::scene
