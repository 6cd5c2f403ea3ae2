#pragma once
// Reading plain config structs from JSON with strict checking: a field of the
// wrong type, out of its range, or not known to the struct is a stegnav::Error
// naming the file and the field, e.g.
//   "configs/eval.json: camera.hfov_deg = 0: must be in (0, 180)".
// It is the strict object view of JsonNode (core/json_node.hpp), the one JSON
// reader: the values, their paths and the messages are JsonNode's, and
// JsonFields adds that every field must be asked for (finish()).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <type_traits>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_node.hpp"

namespace stegnav {

// Parses a JSON file; throws naming the file on a missing file or bad syntax.
nlohmann::json read_json_file(const std::string& path);
// Writes JSON (indented) atomically: a temporary file renamed over `path`.
void write_json_file(const std::string& path, const nlohmann::json& value);

class JsonFields {
 public:
  // `source` names the file (or "--flag") in messages; `prefix` is the dotted
  // path of this object inside it ("" at the top level).
  JsonFields(const nlohmann::json& object, std::string source, std::string prefix = "");

  // Reads `key` into *value when present; keeps the default otherwise.
  template <typename T>
  void read(const char* key, T* value) {
    const nlohmann::json* field = take(key);
    if (field == nullptr) return;
    if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
      // nlohmann's get<T>() would truncate 2.5, wrap 2^40 and convert 1e10
      // with undefined behaviour: only integers that T holds are read
      if (!field->is_number_integer()) node_.member(key).fail_type(type_name<T>());
      const bool fits = field->is_number_unsigned()
                            ? field->get<std::uint64_t>() <= static_cast<std::uint64_t>(std::numeric_limits<T>::max())
                            : field->get<std::int64_t>() >= static_cast<std::int64_t>(std::numeric_limits<T>::min()) &&
                                  (std::is_unsigned_v<T> ||
                                   field->get<std::int64_t>() <= static_cast<std::int64_t>(std::numeric_limits<T>::max()));
      if (!fits) {
        throw Error(cat(where(key), " = ", field->dump(), ": out of range [", +std::numeric_limits<T>::min(), ", ",
                        +std::numeric_limits<T>::max(), "]"));
      }
    }
    try {
      *value = field->get<T>();
    } catch (const nlohmann::json::exception&) {
      node_.member(key).fail_type(type_name<T>());
    }
  }

  // As read(), then checks `valid(*value)`; `requirement` completes the
  // message "must be ...".
  template <typename T, typename Valid>
  void read(const char* key, T* value, Valid valid, const char* requirement) {
    read(key, value);
    if (!valid(*value)) {
      throw Error(cat(where(key), " = ", nlohmann::json(*value).dump(), ": must be ", requirement));
    }
  }

  // Reads `key`, which must be present: throws "<file>: <key>: missing" otherwise.
  template <typename T>
  T required(const char* key) {
    if (!has(key)) throw Error(cat(where(key), ": missing"));
    T value{};
    read(key, &value);
    return value;
  }

  bool has(const char* key) const { return node_.json().contains(key); }
  // The nested object `key` (an empty object when absent).
  JsonFields object(const char* key);
  // Throws for the first field that no read() or object() asked for.
  void finish() const;

  std::string where(const std::string& key) const;
  // This object itself: "run.json: vlm" for a nested section, "vlm.json" at
  // the top level of a file.
  std::string section() const;
  const std::string& source() const { return node_.source(); }

 private:
  const nlohmann::json* take(const char* key);
  template <typename T>
  static const char* type_name() {
    if constexpr (std::is_same_v<T, bool>) return "a boolean";
    else if constexpr (std::is_integral_v<T>) return "an integer";
    else if constexpr (std::is_floating_point_v<T>) return "a number";
    else if constexpr (std::is_same_v<T, std::string>) return "a string";
    else return "a value of another type";
  }

  JsonNode node_;  // the object, its file and its path
  std::set<std::string> seen_;
  static const nlohmann::json kEmptyObject;
};

}  // namespace stegnav
