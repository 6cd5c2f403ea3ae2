#include <catch2/catch.hpp>

#include <string>

#include "stegnav/core/base64.hpp"

using namespace stegnav;

namespace {
std::string encode(const std::string& text) {
  return base64_encode(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}
std::string decode(const std::string& text) {
  const auto bytes = base64_decode(text);
  return std::string(bytes.begin(), bytes.end());
}
}  // namespace

TEST_CASE("base64 matches the RFC 4648 test vectors both ways", "[core]") {
  const std::pair<const char*, const char*> vectors[] = {
      {"", ""},           {"f", "Zg=="},         {"fo", "Zm8="},         {"foo", "Zm9v"},
      {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [plain, coded] : vectors) {
    CHECK(encode(plain) == coded);
    CHECK(decode(coded) == plain);
  }
}

TEST_CASE("base64 round trips every byte value", "[core]") {
  std::string all;
  for (int i = 0; i < 256; ++i) all += static_cast<char>(i);
  CHECK(decode(encode(all)) == all);
  CHECK(encode("\xfb\xff") == "+/8=");
}

TEST_CASE("base64 rejects bad input", "[core]") {
  CHECK_THROWS_WITH(base64_decode("abc"), "base64: length 3 is not a multiple of 4");
  CHECK_THROWS_WITH(base64_decode("ab!d"), "base64: bad character at offset 2");
  CHECK_THROWS_WITH(base64_decode("a=bc"), Catch::Contains("bad character"));
  CHECK_THROWS(base64_decode("ab==abcd"));  // padding before the end
}
