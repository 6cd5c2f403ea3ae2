// Measured figures for docs/vlm.md. Hidden from the normal run; run with
//   ./test_vlm "[.figures]" -s
#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <iostream>

#include "sample_requests.hpp"
#include "stegnav/vlm/image_encoding.hpp"
#include "stegnav/vlm/openai_backend.hpp"
#include "stegnav/vlm/output_parsers.hpp"
#include "stegnav/vlm/request_hash.hpp"
#include "stegnav/vlm/response_cache.hpp"
#include "support/http_test_server.hpp"
#include "support/temp_dir.hpp"

using namespace stegnav;
using namespace stegnav::vlm;
using stegnav::test::HttpTestServer;
using Clock = std::chrono::steady_clock;

namespace {

// Median wall time (in milliseconds) of `runs` calls of `work`.
template <typename Work>
double median_ms(int runs, Work work) {
  std::vector<double> times;
  for (int i = 0; i < runs; ++i) {
    const auto start = Clock::now();
    work(i);
    times.push_back(std::chrono::duration<double, std::milli>(Clock::now() - start).count());
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

// Prompt 3 with seven 1280 x 1280 observations, as the paper sends them.
VlmRequest seven_view_request(int variant) {
  VlmRequest request = samples::navigation_request("target " + std::to_string(variant));
  request.messages[1].parts.clear();
  request.messages[1].parts.push_back(text_part("Question: find the sofa"));
  for (int view = 0; view < 7; ++view) {
    RgbImage image(1280, 1280);
    for (int y = 0; y < 1280; ++y) {
      for (int x = 0; x < 1280; ++x) image.at(x, y, view % 3) = static_cast<std::uint8_t>((x * 7 + y * 3 + view) & 255);
    }
    request.messages[1].parts.push_back(image_part(std::move(image)));
  }
  return request;
}

}  // namespace

TEST_CASE("figures: request overhead, image encoding, cache hits, parsing", "[.figures]") {
  HttpTestServer server(HttpTestServer::sequence({stegnav::test::chat_reply("Object 3")}));
  OpenAiOptions options;
  options.base_url = server.base_url();
  const VlmRequest text_only = samples::stop_request();
  std::cout << "text request on a new backend (new connection): "
            << median_ms(50, [&](int) { OpenAiBackend(options, "k").complete(text_only); }) << " ms (median of 50)\n";
  OpenAiBackend backend(options, "k");
  backend.complete(text_only);  // connection set up
  std::cout << "text request round trip, local server, kept-alive connection: "
            << median_ms(200, [&](int) { backend.complete(text_only); }) << " ms (median of 200)\n";

  const VlmRequest big = seven_view_request(0);
  std::cout << "7 x 1280^2 images -> 512^2 PNG data URLs: "
            << median_ms(5, [&](int) { build_chat_request("m", options.chat, big); }) << " ms\n";
  ChatParameters jpeg = options.chat;
  jpeg.image.format = ImageFormat::jpeg;
  std::cout << "7 x 1280^2 images -> 512^2 JPEG data URLs: "
            << median_ms(5, [&](int) { build_chat_request("m", jpeg, big); }) << " ms\n";
  std::cout << "request body size, 7 PNG views: " << build_chat_request("m", options.chat, big).dump().size() / 1024
            << " KiB; 7 JPEG views: " << build_chat_request("m", jpeg, big).dump().size() / 1024 << " KiB\n";
  std::cout << "7-view request round trip (encode + send 512^2 PNGs): "
            << median_ms(5, [&](int) { backend.complete(big); }) << " ms\n";
  std::cout << "request hash of the 7-view request: "
            << median_ms(5, [&](int) { request_hash(backend.identity(), big); }) << " ms\n";

  stegnav::test::TempDir dir;
  auto inner = std::make_unique<OpenAiBackend>(options, "k");
  CachedBackend cache(std::move(inner), dir.root(), CacheMode::replay_or_record);
  int variant = 0;
  std::cout << "cache miss + record, text request: " << median_ms(100, [&](int) {
    VlmRequest request = text_only;
    request.messages[1].parts[0].text += std::to_string(variant++);
    cache.complete(request);
  }) << " ms (median of 100)\n";
  cache.complete(text_only);
  std::cout << "cache hit, text request: " << median_ms(200, [&](int) { cache.complete(text_only); })
            << " ms (median of 200)\n";
  cache.complete(big);
  std::cout << "cache hit, 7-view request: " << median_ms(5, [&](int) { cache.complete(big); }) << " ms\n";

  const NavigationIds ids{{1, 2, 3}, {7}, {}};
  std::cout << "parse navigation reply: "
            << median_ms(1000, [&](int) { parse_navigation_choice("Object 3\nreasoning", ids); }) * 1000
            << " us\n";
}
