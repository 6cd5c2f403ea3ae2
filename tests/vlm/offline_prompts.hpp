#pragma once
// The five prompt templates of configs/prompts/ filled as the agent fills
// them (docs/event_graph.md), for the offline reasoner's tests, plus small
// synthetic images.
#include <array>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "support/run_command.hpp"

namespace stegnav::vlm::offline_test {

struct Fill {
  std::map<std::string, std::string> fields;  // "<QUESTION>" -> text (may hold several lines)
  std::map<std::string, RgbImage> images;     // "<REFERENCE_IMAGE>" -> image (absent: the line is dropped)
  // "<CANDIDATES>" -> one line and its image per item
  std::map<std::string, std::vector<std::pair<std::string, RgbImage>>> lists;
};

inline std::string template_path(const std::string& name) {
  return stegnav::test::source_dir() + "/configs/prompts/" + name + ".txt";
}

// Fills configs/prompts/<name>.txt: [system] / [user] sections, '#' comments
// dropped, fields replaced, image-marker lines as image parts, list markers
// as a line then an image per item.
inline VlmRequest fill_prompt(const std::string& name, PromptKind kind, const Fill& fill) {
  std::ifstream in(template_path(name));
  if (!in) throw Error(cat(template_path(name), ": cannot open"));
  VlmRequest request;
  request.kind = kind;
  Message* message = nullptr;
  std::string text;
  const auto flush = [&]() {
    if (message != nullptr && !text.empty()) message->parts.push_back(text_part(text));
    text.clear();
  };
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    if (line == "[system]" || line == "[user]") {
      flush();
      request.messages.push_back({line == "[system]" ? Role::system : Role::user, {}});
      message = &request.messages.back();
      continue;
    }
    if (fill.images.count(line) > 0) {
      flush();
      message->parts.push_back(image_part(fill.images.at(line)));
      continue;
    }
    if (line.size() > 2 && line.front() == '<' && line.back() == '>' &&
        line.find("IMAGE") != std::string::npos && fill.lists.count(line) == 0) {
      continue;  // an image marker without an image
    }
    if (line == "<INSTANCE_VIEW>") continue;  // the format section's marker
    if (fill.lists.count(line) > 0) {
      for (const auto& [item, image] : fill.lists.at(line)) {
        text += item + "\n";
        flush();
        message->parts.push_back(image_part(image));
      }
      continue;
    }
    for (const auto& [marker, value] : fill.fields) {
      for (size_t at = line.find(marker); at != std::string::npos; at = line.find(marker, at + value.size())) {
        line.replace(at, marker.size(), value);
      }
    }
    text += line + "\n";
  }
  flush();
  return request;
}

// A w x w image of colour `bg` with a centred square of colour `fg` (half the side).
inline RgbImage square_image(int w, std::array<std::uint8_t, 3> bg, std::array<std::uint8_t, 3> fg) {
  RgbImage image(w, w);
  for (int y = 0; y < w; ++y) {
    for (int x = 0; x < w; ++x) {
      const bool inside = x >= w / 4 && x < 3 * w / 4 && y >= w / 4 && y < 3 * w / 4;
      for (int c = 0; c < 3; ++c) image.at(x, y, c) = inside ? fg[c] : bg[c];
    }
  }
  return image;
}
// A w x w image of one colour (appearance comparisons: a shared background
// would make any two views alike).
inline RgbImage solid(int w, std::array<std::uint8_t, 3> colour) { return square_image(w, colour, colour); }

constexpr std::array<std::uint8_t, 3> kWhite{235, 235, 235};
constexpr std::array<std::uint8_t, 3> kRed{200, 20, 20};
constexpr std::array<std::uint8_t, 3> kBlue{30, 60, 200};
constexpr std::array<std::uint8_t, 3> kGreen{30, 170, 40};

// The reasoner with the repository's priors files (read by absolute path).
inline OfflineReasonerConfig test_config(std::uint64_t seed = 0) {
  OfflineReasonerConfig config;
  config.seed = seed;
  config.priors_path = stegnav::test::source_dir() + "/configs/priors/reasoner.json";
  config.room_priors_path = stegnav::test::source_dir() + "/configs/priors/room_categories.json";
  return config;
}

}  // namespace stegnav::vlm::offline_test
