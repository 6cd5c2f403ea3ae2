#include "stegnav/vlm/image_encoding.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstring>

#include "stegnav/core/error.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/core/base64.hpp"

namespace stegnav::vlm {

std::string_view to_string(ImageFormat format) {
  return format == ImageFormat::png ? "png" : "jpeg";
}

ImageFormat parse_image_format(std::string_view name) {
  if (name == "png") return ImageFormat::png;
  if (name == "jpeg" || name == "jpg") return ImageFormat::jpeg;
  throw Error(cat("unknown image format \"", name, "\" (png or jpeg)"));
}

void ImageEncoding::validate(const std::string& where) const {
  if (size_px < 0 || size_px > 4096) {
    throw Error(cat(where, ".size_px = ", size_px, ": must be 0 (keep) or in [1, 4096]"));
  }
  if (jpeg_quality < 1 || jpeg_quality > 100) {
    throw Error(cat(where, ".jpeg_quality = ", jpeg_quality, ": must be in [1, 100]"));
  }
  if (detail != "auto" && detail != "low" && detail != "high") {
    throw Error(cat(where, ".detail = \"", detail, "\": must be auto, low or high"));
  }
}

RgbImage resize_for_vlm(const RgbImage& image, int size_px) {
  STEGNAV_CHECK(!image.empty(), "resize_for_vlm: empty image");
  if (size_px == 0 || (image.width() == size_px && image.height() == size_px)) return image;
  const cv::Mat source(image.height(), image.width(), CV_8UC3, const_cast<std::uint8_t*>(image.data()));
  // area averaging when shrinking (no aliasing), bilinear when enlarging
  const bool shrinking = image.width() > size_px || image.height() > size_px;
  cv::Mat resized;
  cv::resize(source, resized, cv::Size(size_px, size_px), 0, 0,
             shrinking ? cv::INTER_AREA : cv::INTER_LINEAR);
  RgbImage out(size_px, size_px);
  for (int y = 0; y < size_px; ++y) {
    std::memcpy(out.pixel(0, y), resized.ptr(y), static_cast<size_t>(size_px) * 3);
  }
  return out;
}

std::vector<std::uint8_t> encode_for_vlm(const RgbImage& image, const ImageEncoding& encoding) {
  const RgbImage sized = resize_for_vlm(image, encoding.size_px);
  if (encoding.format == ImageFormat::png) return encode_rgb_png(sized);
  // OpenCV encodes BGR
  const cv::Mat rgb(sized.height(), sized.width(), CV_8UC3, const_cast<std::uint8_t*>(sized.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, encoding.jpeg_quality})) {
    throw Error("vlm image: JPEG encoding failed");
  }
  return bytes;
}

std::string image_data_url(const RgbImage& image, const ImageEncoding& encoding) {
  const std::vector<std::uint8_t> bytes = encode_for_vlm(image, encoding);
  return cat("data:image/", to_string(encoding.format), ";base64,",
             base64_encode(bytes.data(), bytes.size()));
}

}  // namespace stegnav::vlm

namespace stegnav::vlm {

VlmRequest request_as_sent(const VlmRequest& request, const ImageEncoding& encoding) {
  VlmRequest sent = request;
  for (Message& message : sent.messages) {
    for (ContentPart& part : message.parts) {
      if (part.type != ContentPart::Type::image) continue;
      if (encoding.format == ImageFormat::png) {
        part.image = resize_for_vlm(part.image, encoding.size_px);  // PNG is lossless
      } else {
        const std::vector<std::uint8_t> bytes = encode_for_vlm(part.image, encoding);
        part.image = decode_rgb_image(bytes.data(), bytes.size(), "vlm image");
      }
    }
  }
  return sent;
}

}  // namespace stegnav::vlm
