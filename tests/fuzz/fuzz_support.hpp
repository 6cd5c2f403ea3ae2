#pragma once
// Shared by the libFuzzer targets (cmake/Fuzz.cmake). Each target feeds the
// bytes to one parser and catches stegnav::Error, the documented answer to
// bad input; any other exception, a crash, a leak or undefined behaviour is
// a finding. fuzz_require() turns a broken postcondition into one too.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace stegnav::fuzz {

inline std::string input_text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

// The JSON value of the input, nullopt when it is not JSON (the files are
// read through nlohmann's parser, which reports bad syntax as its own
// exception and is fuzzed upstream; what we fuzz is what reads the value).
inline std::optional<nlohmann::json> input_json(const std::uint8_t* data, std::size_t size) {
  nlohmann::json value = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (value.is_discarded()) return std::nullopt;
  return value;
}

// Aborts (a libFuzzer crash with the input saved) when `condition` is false.
inline void fuzz_require(bool condition, const char* what) {
  if (condition) return;
  std::fprintf(stderr, "fuzz postcondition failed: %s\n", what);
  std::abort();
}

}  // namespace stegnav::fuzz
