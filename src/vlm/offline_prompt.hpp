#pragma once
// The offline reasoner's view of a request (private to src/vlm): the text of
// the messages as lines, each line with the image that follows it, and the
// prompt recognised from distinctive lines of the five templates.
#include <string>
#include <string_view>
#include <vector>

#include "stegnav/core/image.hpp"
#include "stegnav/vlm/message.hpp"

namespace stegnav::vlm::offline {

enum class Prompt { unknown, prefilter, grounding, navigation, verification, identity };

struct PromptText {
  Prompt prompt = Prompt::unknown;
  std::string system;              // the system messages' text
  std::vector<std::string> lines;  // the first user message's text lines, trimmed, empty ones dropped
  std::vector<int> image_of_line;  // per line: index in `images` of the image right after it, or -1
  std::vector<RgbImage> images;    // the first user message's images, in order
  std::string all_text;            // system and user text, for seeding the noise

  // The image after line i, or nullptr.
  const RgbImage* image_after(size_t line) const;
};

// Reads the messages (only their text and images): the system messages and
// the first user message (a re-ask's later messages are not the task).
PromptText read_prompt(const std::vector<Message>& messages);

// The prompt whose distinctive phrases all appear (lower-cased) in `text`;
// unknown when none or several do.
Prompt recognise_prompt(std::string_view text);

}  // namespace stegnav::vlm::offline
