#pragma once
// HM3D's `<name>.semantic.txt`: a first line containing
// "HM3D Semantic Annotations", then one object a line:
//   id,HEXCOLOR,"category",region_id
// The category is quoted and may contain commas. The id is the instance id
// used everywhere in the project (0 = unknown).
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

namespace stegnav::sim {

struct SemanticObject {
  std::uint32_t id = 0;         // instance id, >= 1
  std::uint32_t color_rgb = 0;  // 0xRRGGBB as written in the file
  std::string category;         // e.g. "chair", "kitchen cabinet"
  int region_id = -1;           // room / region index, -1 = none
};

class SemanticAnnotations {
 public:
  SemanticAnnotations() = default;
  explicit SemanticAnnotations(std::vector<SemanticObject> objects);

  const std::vector<SemanticObject>& objects() const { return objects_; }
  bool empty() const { return objects_.empty(); }
  // nullptr when the id is not annotated.
  const SemanticObject* find(std::uint32_t id) const;
  // Instance id painted with this colour, 0 when none.
  std::uint32_t id_for_color(std::uint32_t color_rgb) const;

 private:
  std::vector<SemanticObject> objects_;
  std::unordered_map<std::uint32_t, size_t> by_id_;
  std::unordered_map<std::uint32_t, std::uint32_t> id_by_color_;
};

// Throws stegnav::Error naming the file and line of the first bad line.
SemanticAnnotations read_semantic_txt(const std::string& path);
SemanticAnnotations parse_semantic_txt(const std::string& text, const std::string& source);
void write_semantic_txt(const std::string& path, const SemanticAnnotations& annotations);
std::string format_semantic_txt(const SemanticAnnotations& annotations);

}  // namespace stegnav::sim
