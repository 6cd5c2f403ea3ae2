#include "stegnav/agent/prompt_template.hpp"

#include <fstream>
#include <sstream>

#include "stegnav/core/error.hpp"
#include "stegnav/core/sha256.hpp"

namespace stegnav::agent {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open prompt template"));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string trim_right(std::string line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
  return line;
}

// "<NAME>" when the whole line is one marker, else "".
std::string whole_line_marker(const std::string& line) {
  if (line.size() < 3 || line.front() != '<' || line.back() != '>') return "";
  for (size_t i = 1; i + 1 < line.size(); ++i) {
    const char c = line[i];
    if (!(c == '_' || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9'))) return "";
  }
  return line.substr(1, line.size() - 2);
}

// replaces every <NAME> of `fields` in the line; leaves others (the
// templates' format descriptions such as <ID>) untouched
std::string substitute(const std::string& line, const std::map<std::string, std::string>& fields) {
  std::string out;
  size_t i = 0;
  while (i < line.size()) {
    if (line[i] == '<') {
      const size_t close = line.find('>', i);
      if (close != std::string::npos) {
        const auto field = fields.find(line.substr(i + 1, close - i - 1));
        if (field != fields.end()) {
          out += field->second;
          i = close + 1;
          continue;
        }
      }
    }
    out += line[i++];
  }
  return out;
}

// accumulates text lines and image parts of one message
class PartBuilder {
 public:
  void line(const std::string& text) {
    text_ += text;
    text_ += '\n';
  }
  void image(const RgbImage& image) {
    flush();
    parts_.push_back(vlm::image_part(image));
  }
  std::vector<vlm::ContentPart> finish() {
    flush();
    return std::move(parts_);
  }

 private:
  void flush() {
    // a part never starts or ends with blank lines
    size_t begin = text_.find_first_not_of('\n');
    size_t end = text_.find_last_not_of('\n');
    if (begin != std::string::npos) parts_.push_back(vlm::text_part(text_.substr(begin, end - begin + 1)));
    text_.clear();
  }
  std::string text_;
  std::vector<vlm::ContentPart> parts_;
};

}  // namespace

PromptTemplate PromptTemplate::load(const std::string& path, vlm::PromptKind kind) {
  PromptTemplate t;
  t.path_ = path;
  t.kind_ = kind;
  const std::string bytes = read_file(path);
  t.hash_ = sha256_hex(bytes);
  std::istringstream in(bytes);
  std::string line;
  std::vector<std::string>* section = nullptr;
  int line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    line = trim_right(line);
    if (!line.empty() && line[0] == '#') continue;
    if (line == "[system]") {
      section = &t.system_lines_;
    } else if (line == "[user]") {
      section = &t.user_lines_;
    } else if (section == nullptr) {
      if (!line.empty()) throw Error(cat(path, ":", line_number, ": text before the [system] or [user] section"));
    } else {
      section->push_back(line);
    }
  }
  if (t.user_lines_.empty()) throw Error(cat(path, ": no [user] section"));
  return t;
}

vlm::VlmRequest PromptTemplate::fill(const PromptFields& fields) const {
  vlm::VlmRequest request;
  request.kind = kind_;
  auto build = [&](const std::vector<std::string>& lines, bool images_allowed) {
    PartBuilder parts;
    for (const std::string& line : lines) {
      const std::string marker = whole_line_marker(line);
      if (!marker.empty() && fields.text.count(marker) == 0) {
        if (const auto list = fields.lists.find(marker); list != fields.lists.end()) {
          for (const PromptListItem& item : list->second) {
            parts.line(item.text);
            if (!item.image.empty() && images_allowed) parts.image(item.image);
          }
          if (list->second.empty()) parts.line("(none)");
          continue;
        }
        if (const auto image = fields.images.find(marker); image != fields.images.end()) {
          if (!image->second.empty() && images_allowed) parts.image(image->second);
          continue;
        }
        if (marker.find("IMAGE") != std::string::npos || marker.find("VIEW") != std::string::npos) {
          continue;  // an image marker with no image: dropped
        }
        throw Error(cat(path_, ": marker <", marker, "> was not filled"));
      }
      parts.line(substitute(line, fields.text));
    }
    return parts.finish();
  };
  if (!system_lines_.empty()) {
    vlm::Message system{vlm::Role::system, build(system_lines_, false)};
    if (!system.parts.empty()) request.messages.push_back(std::move(system));
  }
  request.messages.push_back(vlm::Message{vlm::Role::user, build(user_lines_, true)});
  return request;
}

PromptSet PromptSet::load(const std::string& folder) {
  const std::string dir = folder.empty() || folder.back() == '/' ? folder : folder + "/";
  return PromptSet{
      PromptTemplate::load(dir + "prefilter.txt", vlm::PromptKind::category_prefilter),
      PromptTemplate::load(dir + "grounding.txt", vlm::PromptKind::instance_grounding),
      PromptTemplate::load(dir + "navigation.txt", vlm::PromptKind::navigation),
      PromptTemplate::load(dir + "verification.txt", vlm::PromptKind::stop_verification),
      PromptTemplate::load(dir + "identity.txt", vlm::PromptKind::identity_verification),
  };
}

std::map<std::string, std::string> PromptSet::hashes() const {
  return {{"prefilter.txt", prefilter.hash()},       {"grounding.txt", grounding.hash()},
          {"navigation.txt", navigation.hash()},     {"verification.txt", verification.hash()},
          {"identity.txt", identity.hash()}};
}

}  // namespace stegnav::agent
