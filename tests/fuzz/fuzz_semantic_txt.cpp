// HM3D `semantic.txt` (sim::parse_semantic_txt). What parses must format and
// parse back to the same objects (format may refuse a category with a line
// break in it, with a stegnav::Error).
#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/semantic_txt.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  sim::SemanticAnnotations annotations;
  std::string written;
  try {
    annotations = sim::parse_semantic_txt(fuzz::input_text(data, size), "fuzz.semantic.txt");
    written = sim::format_semantic_txt(annotations);
  } catch (const Error&) {
    return 0;
  }
  for (const sim::SemanticObject& object : annotations.objects()) {
    fuzz::fuzz_require(object.id != 0, "no object has the reserved id 0");
    fuzz::fuzz_require(annotations.find(object.id) == &object, "find() returns the object of an id");
    fuzz::fuzz_require(annotations.id_for_color(object.color_rgb) == object.id, "colours map back to ids");
  }
  const sim::SemanticAnnotations again = sim::parse_semantic_txt(written, "written.semantic.txt");
  fuzz::fuzz_require(again.objects().size() == annotations.objects().size(), "object count survives a round trip");
  for (size_t i = 0; i < again.objects().size(); ++i) {
    const sim::SemanticObject& a = annotations.objects()[i];
    const sim::SemanticObject& b = again.objects()[i];
    fuzz::fuzz_require(a.id == b.id && a.color_rgb == b.color_rgb && a.category == b.category &&
                           a.region_id == b.region_id,
                       "objects survive a round trip");
  }
  return 0;
}
