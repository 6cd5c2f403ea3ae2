#include "stegnav/core/base64.hpp"

#include "stegnav/core/error.hpp"

namespace stegnav {
namespace {

constexpr const char* kAlphabet =
    "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The 6-bit value of one character, -1 outside the alphabet.
int sextet(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

}  // namespace

std::string base64_encode(const std::uint8_t* bytes, size_t size) {
  std::string text;
  text.reserve((size + 2) / 3 * 4);
  // three bytes make four characters; the last group is padded with '='
  for (size_t i = 0; i < size; i += 3) {
    const size_t left = size - i;
    std::uint32_t group = std::uint32_t(bytes[i]) << 16;
    if (left > 1) group |= std::uint32_t(bytes[i + 1]) << 8;
    if (left > 2) group |= bytes[i + 2];
    text += kAlphabet[(group >> 18) & 63];
    text += kAlphabet[(group >> 12) & 63];
    text += left > 1 ? kAlphabet[(group >> 6) & 63] : '=';
    text += left > 2 ? kAlphabet[group & 63] : '=';
  }
  return text;
}

std::vector<std::uint8_t> base64_decode(std::string_view text) {
  if (text.size() % 4 != 0) throw Error(cat("base64: length ", text.size(), " is not a multiple of 4"));
  std::vector<std::uint8_t> bytes;
  bytes.reserve(text.size() / 4 * 3);
  for (size_t i = 0; i < text.size(); i += 4) {
    const bool last = i + 4 == text.size();
    // padding may only end the last group: "xx==" or "xxx="
    int padding = 0;
    if (last && text[i + 3] == '=') padding = text[i + 2] == '=' ? 2 : 1;
    std::uint32_t group = 0;
    for (int k = 0; k < 4; ++k) {
      const int value = k >= 4 - padding ? 0 : sextet(text[i + k]);
      if (value < 0) throw Error(cat("base64: bad character at offset ", i + k));
      group = (group << 6) | std::uint32_t(value);
    }
    bytes.push_back(std::uint8_t(group >> 16));
    if (padding < 2) bytes.push_back(std::uint8_t(group >> 8));
    if (padding < 1) bytes.push_back(std::uint8_t(group));
  }
  return bytes;
}

}  // namespace stegnav
