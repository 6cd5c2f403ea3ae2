#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "stegnav/core/image_io.hpp"
#include "stegnav/core/base64.hpp"
#include "stegnav/vlm/image_encoding.hpp"
#include "sample_requests.hpp"

using namespace stegnav;
using namespace stegnav::vlm;

namespace {

// Left half red, right half blue.
RgbImage two_colour_image(int width_px, int height_px) {
  RgbImage image(width_px, height_px);
  for (int y = 0; y < height_px; ++y) {
    for (int x = 0; x < width_px; ++x) {
      image.at(x, y, x < width_px / 2 ? 0 : 2) = 255;
    }
  }
  return image;
}

RgbImage decode_data_url(const std::string& url, const std::string& prefix) {
  REQUIRE(url.rfind(prefix, 0) == 0);
  const auto bytes = base64_decode(url.substr(prefix.size()));
  return decode_rgb_image(bytes.data(), bytes.size(), "data url");
}

}  // namespace

TEST_CASE("images are sent as 512 x 512 PNG data URLs by default", "[vlm]") {
  const RgbImage image = two_colour_image(1280, 1280);
  const RgbImage sent = decode_data_url(image_data_url(image, ImageEncoding{}), "data:image/png;base64,");
  CHECK(sent.width() == 512);
  CHECK(sent.height() == 512);
  // the colours survive the area resize away from the seam
  CHECK(int(sent.at(100, 200, 0)) == 255);
  CHECK(int(sent.at(400, 200, 2)) == 255);
  CHECK(int(sent.at(400, 200, 0)) == 0);
}

TEST_CASE("JPEG encoding and keeping the size are options", "[vlm]") {
  ImageEncoding encoding;
  encoding.format = ImageFormat::jpeg;
  encoding.size_px = 0;
  const RgbImage sent = decode_data_url(image_data_url(two_colour_image(64, 48), encoding),
                                        "data:image/jpeg;base64,");
  CHECK(sent.width() == 64);
  CHECK(sent.height() == 48);
  CHECK(int(sent.at(8, 8, 0)) > 200);
}

TEST_CASE("a non-square image is stretched to the square size", "[vlm]") {
  const RgbImage resized = resize_for_vlm(two_colour_image(40, 20), 32);
  CHECK(resized.width() == 32);
  CHECK(resized.height() == 32);
}

TEST_CASE("image encoding settings are validated", "[vlm]") {
  ImageEncoding encoding;
  encoding.jpeg_quality = 0;
  CHECK_THROWS_WITH(encoding.validate("vlm.json: image"),
                    "vlm.json: image.jpeg_quality = 0: must be in [1, 100]");
  encoding = ImageEncoding{};
  encoding.detail = "medium";
  CHECK_THROWS_WITH(encoding.validate("x"), "x.detail = \"medium\": must be auto, low or high");
  CHECK(parse_image_format("jpg") == ImageFormat::jpeg);
  CHECK_THROWS_WITH(parse_image_format("gif"), "unknown image format \"gif\" (png or jpeg)");
}

TEST_CASE("a request as sent holds the images the model decodes", "[vlm]") {
  const VlmRequest request = samples::navigation_request();
  for (ImageFormat format : {ImageFormat::png, ImageFormat::jpeg}) {
    ImageEncoding encoding;
    encoding.format = format;
    const VlmRequest sent = request_as_sent(request, encoding);
    const RgbImage& image = sent.messages[1].parts[1].image;
    const std::string prefix = format == ImageFormat::png ? "data:image/png;base64," : "data:image/jpeg;base64,";
    CHECK(image == decode_data_url(image_data_url(request.messages[1].parts[1].image, encoding), prefix));
    CHECK(image.width() == 512);
    CHECK(sent.messages[1].parts[0].text == request.messages[1].parts[0].text);
  }
}
