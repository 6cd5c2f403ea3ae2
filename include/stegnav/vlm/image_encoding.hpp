#pragma once
// Images as the chat endpoint receives them: resized (the paper sends
// 512 x 512), encoded as PNG or JPEG and wrapped in a base64 data URL.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "stegnav/core/image.hpp"
#include "stegnav/vlm/message.hpp"

namespace stegnav::vlm {

enum class ImageFormat { png, jpeg };
std::string_view to_string(ImageFormat format);
// "png" or "jpeg" ("jpg" too); throws stegnav::Error otherwise.
ImageFormat parse_image_format(std::string_view name);

struct ImageEncoding {
  int size_px = 512;                    // square side the image is resized to (in pixels); 0 = keep its size
  ImageFormat format = ImageFormat::png;  // container sent to the model
  int jpeg_quality = 90;                // JPEG quality in [1, 100] (ignored for PNG)
  std::string detail = "auto";          // the chat API's image_url.detail: auto, low or high

  // Throws stegnav::Error naming the bad field (prefix `where`, e.g. "vlm.json: image").
  void validate(const std::string& where) const;
};

// Resizes to size_px x size_px (stretching a non-square image, area
// interpolation when shrinking), unless size_px is 0 or the size already fits.
RgbImage resize_for_vlm(const RgbImage& image, int size_px);
// The encoded bytes (after resizing).
std::vector<std::uint8_t> encode_for_vlm(const RgbImage& image, const ImageEncoding& encoding);
// "data:image/png;base64,...." or "data:image/jpeg;base64,....".
std::string image_data_url(const RgbImage& image, const ImageEncoding& encoding);
// The request with every image as the model decodes it from its data URL
// (resized; for JPEG, through the lossy codec): what a backend that is not
// HTTP, such as the offline reasoner, should look at.
VlmRequest request_as_sent(const VlmRequest& request, const ImageEncoding& encoding);

}  // namespace stegnav::vlm
