#pragma once
// Small text helpers for the reply parsers (private to src/vlm).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace stegnav::vlm::detail {

// The reply's lines with surrounding white space trimmed, empty ones dropped.
std::vector<std::string> non_empty_lines(std::string_view text);
std::string trim(std::string_view text);
std::string lower(std::string_view text);
// Drops markdown decoration around an answer: a leading list bullet ("- ",
// "* "), wrapping '*', '_', '`', '"' and a single trailing '.'.
std::string strip_decoration(std::string_view line);
// Drops a leading list bullet ("- ", "* ") only.
std::string strip_bullet(std::string_view line);
// A non-negative decimal integer of at most 9 digits, the whole token.
std::optional<int> parse_id(std::string_view token);
// A finite decimal number, the whole token.
std::optional<double> parse_number(std::string_view token);
// Splits off the first white-space separated word; returns it and leaves the rest (trimmed) in *rest.
std::string first_word(std::string_view text, std::string* rest);
// The first 60 characters of a line, for error messages.
std::string quote(std::string_view line);

}  // namespace stegnav::vlm::detail
