#pragma once
// Standard base64 (RFC 4648, alphabet A-Z a-z 0-9 + /, with '=' padding), for
// image data URLs.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace stegnav {

std::string base64_encode(const std::uint8_t* bytes, size_t size);
// Throws stegnav::Error on a character outside the alphabet, a length that is
// not a multiple of 4, or misplaced padding.
std::vector<std::uint8_t> base64_decode(std::string_view text);

}  // namespace stegnav
