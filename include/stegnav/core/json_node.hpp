#pragma once
// The one strict JSON reader: a JSON value with where it sits, so that a
// missing field or one of the wrong type is a stegnav::Error naming the file,
// the context and the field, e.g.
//   "content/X.json.gz: episode 3: start_position[1]: expected a number, got "abc"".
// Read as it is (episode files, result lines), fields nobody asks for are
// ignored: real files carry more than we read. JsonFields
// (core/json_fields.hpp) is its strict object view for config structs, which
// also rejects a field nobody asked for.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "stegnav/core/error.hpp"
#include "stegnav/core/geometry.hpp"

namespace stegnav {

class JsonNode {
 public:
  // `context` is "" or ends with ": " ("episode 3: "); `path` is the
  // field's path inside it ("tasks[2][1]").
  JsonNode(const nlohmann::json& value, std::string source, std::string context, std::string path);

  const nlohmann::json& json() const { return value_; }
  const std::string& source() const { return source_; }  // the file (or "--flag")
  const std::string& path() const { return path_; }      // "" at the top level
  // The member `key` (null when absent), named path.key in messages.
  JsonNode member(const char* key) const;
  bool is_null() const { return value_.is_null(); }
  // A required member (throws when absent) or an optional one (nullopt when
  // absent or null).
  JsonNode at(const char* key) const;
  std::optional<JsonNode> find(const char* key) const;
  // Array access: throws unless this is an array (of `size` elements).
  size_t array_size() const;
  void expect_size(size_t size) const;
  JsonNode element(size_t index) const;
  // The members of an object, in key order.
  std::vector<std::pair<std::string, JsonNode>> members() const;

  double number() const;
  int integer() const;
  std::string string() const;
  Vec3f vec3() const;
  QuatXyzw quat() const;
  std::vector<std::string> strings() const;

  // The same value read under another context (once an episode's id is known).
  JsonNode within(std::string context, std::string path) const;
  [[noreturn]] void fail(const std::string& problem) const;
  [[noreturn]] void fail_type(const char* expected) const;

 private:
  const nlohmann::json& value_;
  std::string source_;
  std::string context_;
  std::string path_;
};

// A short rendering of a value for messages (at most 60 characters).
std::string shown_json(const nlohmann::json& value);

// Rounds to 1e-5 (as GOAT-Bench's files): short, stable numbers in written files.
double round5(double value);
nlohmann::json vec3_json(const Vec3f& v);
nlohmann::json quat_json(const QuatXyzw& q);

}  // namespace stegnav
