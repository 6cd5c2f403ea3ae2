#include "stegnav/sim/semantic_txt.hpp"

#include <cctype>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>

#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

constexpr std::string_view kHeader = "HM3D Semantic Annotations";

// A cursor over one line; every failure names "<source>:<line>:".
class LineReader {
 public:
  LineReader(std::string_view line, const std::string& source, size_t line_number)
      : line_(line), where_(cat(source, ":", line_number, ": ")) {}

  [[noreturn]] void fail(const std::string& what) const { throw Error(where_ + what); }

  // Text up to the next ',' (consumed), or up to the end of the line when
  // `last` is set; a missing comma is reported as a missing `next_field`.
  std::string_view field(const char* next_field, bool last = false) {
    const size_t comma = line_.find(',', pos_);
    if (last) {
      if (comma != std::string_view::npos) fail(cat("unexpected text after ", next_field));
      return take(line_.size());
    }
    if (comma == std::string_view::npos) fail(cat("missing field '", next_field, "'"));
    const std::string_view text = take(comma);
    ++pos_;
    return text;
  }

  // A double-quoted string ("" inside stands for one quote), then a ','.
  std::string quoted(const char* what) {
    if (pos_ >= line_.size() || line_[pos_] != '"') fail(cat(what, " must start with '\"'"));
    std::string text;
    for (size_t i = pos_ + 1; i < line_.size(); ++i) {
      if (line_[i] != '"') {
        text += line_[i];
      } else if (i + 1 < line_.size() && line_[i + 1] == '"') {
        text += '"';
        ++i;
      } else {
        pos_ = i + 1;
        if (pos_ >= line_.size() || line_[pos_] != ',') fail("missing field 'region_id'");
        ++pos_;
        return text;
      }
    }
    fail(cat("unterminated quote in ", what));
  }

 private:
  std::string_view take(size_t end) {
    const std::string_view text = line_.substr(pos_, end - pos_);
    pos_ = end;
    return text;
  }

  std::string_view line_;
  std::string where_;
  size_t pos_ = 0;
};

bool is_decimal(std::string_view text) {
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return !text.empty();
}

bool is_hex(std::string_view text) {
  for (char c : text) {
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  }
  return !text.empty();
}

std::uint32_t parse_id(const LineReader& reader, std::string_view text) {
  if (!is_decimal(text)) reader.fail(cat("id '", text, "' is not a positive integer"));
  if (text.size() > 10 || std::stoull(std::string(text)) > std::numeric_limits<std::uint32_t>::max()) {
    reader.fail(cat("id ", text, " is too large"));
  }
  const unsigned long long id = std::stoull(std::string(text));
  if (id == 0) reader.fail("id 0 is reserved for 'no instance'");
  return static_cast<std::uint32_t>(id);
}

std::uint32_t parse_color(const LineReader& reader, std::string_view text) {
  if (text.size() != 6 || !is_hex(text)) {
    reader.fail(cat("colour '", text, "' is not 6 hex digits (RRGGBB)"));
  }
  return static_cast<std::uint32_t>(std::stoul(std::string(text), nullptr, 16));
}

int parse_region(const LineReader& reader, std::string_view text) {
  const std::string_view digits = (!text.empty() && text[0] == '-') ? text.substr(1) : text;
  if (!is_decimal(digits)) reader.fail(cat("region id '", text, "' is not an integer"));
  if (digits.size() > 9) reader.fail(cat("region id ", text, " is out of range"));
  return std::stoi(std::string(text));
}

SemanticObject parse_object_line(std::string_view line, const std::string& source, size_t number) {
  LineReader reader(line, source, number);
  SemanticObject object;
  object.id = parse_id(reader, reader.field("color"));
  object.color_rgb = parse_color(reader, reader.field("category"));
  object.category = reader.quoted("category");
  object.region_id = parse_region(reader, reader.field("region_id", true));
  return object;
}

// Splits into lines, dropping a '\r' before each '\n'.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

bool is_blank(std::string_view line) {
  for (char c : line) {
    if (!std::isspace(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

std::string hex_color(std::uint32_t color_rgb) {
  char text[8];
  std::snprintf(text, sizeof(text), "%06X", static_cast<unsigned>(color_rgb));
  return text;
}

std::string quote(const std::string& category) {
  std::string text = "\"";
  for (char c : category) {
    if (c == '\n' || c == '\r') throw Error(cat("category '", category, "' contains a line break"));
    text += c;
    if (c == '"') text += '"';
  }
  return text + "\"";
}

}  // namespace

SemanticAnnotations::SemanticAnnotations(std::vector<SemanticObject> objects)
    : objects_(std::move(objects)) {
  for (size_t i = 0; i < objects_.size(); ++i) {
    const SemanticObject& object = objects_[i];
    if (object.id == 0) throw Error("semantic annotations: id 0 is reserved for 'no instance'");
    if (object.color_rgb > 0xFFFFFF) {
      throw Error(cat("semantic annotations: id ", object.id, ": colour ", object.color_rgb,
                      " does not fit 0xRRGGBB"));
    }
    if (!by_id_.emplace(object.id, i).second) {
      throw Error(cat("semantic annotations: duplicate id ", object.id));
    }
    if (!id_by_color_.emplace(object.color_rgb, object.id).second) {
      throw Error(cat("semantic annotations: colour ", hex_color(object.color_rgb), " of id ",
                      object.id, " is already used by id ", id_by_color_.at(object.color_rgb)));
    }
  }
}

const SemanticObject* SemanticAnnotations::find(std::uint32_t id) const {
  const auto it = by_id_.find(id);
  return it == by_id_.end() ? nullptr : &objects_[it->second];
}

std::uint32_t SemanticAnnotations::id_for_color(std::uint32_t color_rgb) const {
  const auto it = id_by_color_.find(color_rgb);
  return it == id_by_color_.end() ? 0u : it->second;
}

SemanticAnnotations read_semantic_txt(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open file"));
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw Error(cat(path, ": cannot read file"));
  return parse_semantic_txt(text.str(), path);
}

SemanticAnnotations parse_semantic_txt(const std::string& text, const std::string& source) {
  const std::vector<std::string_view> lines = split_lines(text);
  if (lines[0].find(kHeader) == std::string_view::npos) {
    throw Error(cat(source, ":1: missing header line \"", kHeader, "\""));
  }
  // the last non-blank line: blank lines may only trail it
  size_t end = lines.size();
  while (end > 1 && is_blank(lines[end - 1])) --end;

  std::vector<SemanticObject> objects;
  std::unordered_map<std::uint32_t, size_t> line_of_id, line_of_color;
  for (size_t i = 1; i < end; ++i) {
    const size_t number = i + 1;
    if (is_blank(lines[i])) throw Error(cat(source, ":", number, ": empty line before the last object"));
    SemanticObject object = parse_object_line(lines[i], source, number);
    // one line per id, one id per colour
    if (!line_of_id.emplace(object.id, number).second) {
      throw Error(cat(source, ":", number, ": duplicate id ", object.id, " (first on line ",
                      line_of_id.at(object.id), ")"));
    }
    if (!line_of_color.emplace(object.color_rgb, number).second) {
      throw Error(cat(source, ":", number, ": duplicate colour ", hex_color(object.color_rgb),
                      " (first on line ", line_of_color.at(object.color_rgb), ")"));
    }
    objects.push_back(std::move(object));
  }
  return SemanticAnnotations(std::move(objects));
}

std::string format_semantic_txt(const SemanticAnnotations& annotations) {
  std::string text = cat(kHeader, "\n");
  for (const SemanticObject& object : annotations.objects()) {
    text += cat(object.id, ",", hex_color(object.color_rgb), ",", quote(object.category), ",",
                object.region_id, "\n");
  }
  return text;
}

void write_semantic_txt(const std::string& path, const SemanticAnnotations& annotations) {
  const std::string text = format_semantic_txt(annotations);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error(cat(path, ": cannot write file"));
  out << text;
  out.flush();
  if (!out) throw Error(cat(path, ": cannot write file"));
}

}  // namespace stegnav::sim
