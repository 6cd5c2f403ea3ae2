#pragma once
// Requests shaped like the paper's prompts, for the VLM tests.
#include <string>

#include "stegnav/vlm/message.hpp"

namespace stegnav::vlm::samples {

// A w x h image filled with one colour.
inline RgbImage solid_image(int width_px, int height_px, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  RgbImage image(width_px, height_px);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      image.at(x, y, 0) = r;
      image.at(x, y, 1) = g;
      image.at(x, y, 2) = b;
    }
  }
  return image;
}

// Prompt 3 with a reference image and two observations.
inline VlmRequest navigation_request(const std::string& question = "Find the red armchair") {
  VlmRequest request;
  request.kind = PromptKind::navigation;
  request.messages.push_back(
      {Role::system,
       {text_part("You are an agent navigating an indoor scene. Reason over a spatio-temporal "
                  "event graph and choose the next navigation goal. Find the requested target "
                  "within 50 high-level steps.")}});
  request.messages.push_back(
      {Role::user,
       {text_part("Question: " + question), image_part(solid_image(64, 64, 200, 10, 10)),
        text_part("Object 3: armchair, living room\nFrontier 7: gain 4.2 m2, cost 3.10 m"),
        image_part(solid_image(96, 80, 20, 120, 30)),
        text_part("Output exactly one of Object <ID>, Frontier <ID>, or Image <ID>, <CLASS> on "
                  "the first line.")}});
  return request;
}

// Prompt 4, text only.
inline VlmRequest stop_request() {
  VlmRequest request;
  request.kind = PromptKind::stop_verification;
  request.messages.push_back({Role::system, {text_part("You are an indoor navigation agent verifying "
                                                       "whether the requested target has been reached.")}});
  request.messages.push_back({Role::user, {text_part("Question: the sofa\nAnswer Yes or No on the first line.")}});
  return request;
}

}  // namespace stegnav::vlm::samples
