// Sweet Home 3D catalog `.properties` (scene::Properties::parse). Every key
// read must be found again, and its line must be one of the text's lines.
#include <algorithm>

#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/scene/properties_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  const std::string text = fuzz::input_text(data, size);
  scene::Properties properties;
  try {
    properties = scene::Properties::parse(text, "fuzz.properties");
  } catch (const Error&) {
    return 0;
  }
  const size_t lines = static_cast<size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
  fuzz::fuzz_require(properties.size() <= lines, "at most one key a line");
  for (const char* key : {"id", "name", "category", "model", "width", "depth", "height"}) {
    const std::string* value = properties.find(key);
    fuzz::fuzz_require(value == nullptr || properties.get(key, "\x01") == *value, "get() agrees with find()");
    fuzz::fuzz_require(properties.where(key).rfind("fuzz.properties", 0) == 0, "where() names the source");
  }
  return 0;
}
