#pragma once
// One field list per config struct, used to read, write and compare it
// (Drake's Serialize(Archive*) idea). A config struct lists its fields once:
//
//   struct NavMeshSettings {
//     double cell_size_m = 0.05;
//     template <typename Archive>
//     void serialize(Archive* a) {
//       a->field("cell_size_m", &cell_size_m);
//     }
//   };
//
// and that one list reads it from JSON (strictly: a field of the wrong type or
// not in the list is an error naming the file and the field), writes every
// field of it to JSON (what a run's manifest records), and so compares two
// configs field by field (config_differences of their JSON).
//
// The archive calls a list may make:
//   a->field(key, &value)                         a JSON-typed value
//   a->field(key, &value, valid, "requirement")   ... checked when read
//   a->field_as(key, &value, encode, decode)      stored as encode(value);
//                                                 decode(stored) may throw stegnav::Error
//   a->field_as(key, &value, encode, decode, valid, "requirement")
//   a->section(key, &sub)                         a nested struct with its own serialize()
//   a->group(key, [&](auto* g) { ... })           a nested object listed inline
//   a->json(key, &value)                          any JSON, checked by the struct itself
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav {

// Reads fields from a JSON object over their defaults.
class ConfigReader {
 public:
  static constexpr bool kReading = true;
  explicit ConfigReader(JsonFields* fields) : fields_(fields) {}

  template <typename T>
  void field(const char* key, T* value) {
    fields_->read(key, value);
  }
  template <typename T, typename Valid>
  void field(const char* key, T* value, Valid valid, const char* requirement) {
    fields_->read(key, value, valid, requirement);
  }
  template <typename T, typename Encode, typename Decode>
  void field_as(const char* key, T* value, Encode encode, Decode decode) {
    auto stored = encode(*value);
    fields_->read(key, &stored);
    if (!fields_->has(key)) return;
    try {
      *value = decode(stored);
    } catch (const Error& e) {
      throw Error(cat(fields_->where(key), ": ", e.what()));
    }
  }
  // ... with the stored form checked before it is decoded
  template <typename T, typename Encode, typename Decode, typename Valid>
  void field_as(const char* key, T* value, Encode encode, Decode decode, Valid valid, const char* requirement) {
    auto stored = encode(*value);
    fields_->read(key, &stored, valid, requirement);
    if (fields_->has(key)) *value = decode(stored);
  }
  template <typename S>
  void section(const char* key, S* sub) {
    group(key, [sub](auto* a) { sub->serialize(a); });
  }
  template <typename F>
  void group(const char* key, F list) {
    JsonFields nested = fields_->object(key);
    ConfigReader reader(&nested);
    list(&reader);
    nested.finish();
  }
  void json(const char* key, nlohmann::json* value) { fields_->read(key, value); }

  // The JSON object being read, for lists with a field of their own format.
  JsonFields& fields() { return *fields_; }

 private:
  JsonFields* fields_;
};

// Writes every field into a JSON object.
class ConfigWriter {
 public:
  static constexpr bool kReading = false;
  explicit ConfigWriter(nlohmann::json* out) : out_(out) {}

  template <typename T>
  void field(const char* key, T* value) {
    (*out_)[key] = *value;
  }
  template <typename T, typename Valid>
  void field(const char* key, T* value, Valid, const char*) {
    (*out_)[key] = *value;
  }
  template <typename T, typename Encode, typename Decode>
  void field_as(const char* key, T* value, Encode encode, Decode) {
    (*out_)[key] = encode(*value);
  }
  template <typename T, typename Encode, typename Decode, typename Valid>
  void field_as(const char* key, T* value, Encode encode, Decode, Valid, const char*) {
    (*out_)[key] = encode(*value);
  }
  template <typename S>
  void section(const char* key, S* sub) {
    group(key, [sub](auto* a) { sub->serialize(a); });
  }
  template <typename F>
  void group(const char* key, F list) {
    nlohmann::json nested = nlohmann::json::object();
    ConfigWriter writer(&nested);
    list(&writer);
    (*out_)[key] = std::move(nested);
  }
  void json(const char* key, nlohmann::json* value) { (*out_)[key] = *value; }

 private:
  nlohmann::json* out_;
};

// Reads `object` (a file's top level when `prefix` is "", else the section
// `prefix` of it) into *config over its current values; throws naming
// `source` and the field for an unknown or ill-typed field.
template <typename S>
void read_config_fields(const nlohmann::json& object, const std::string& source, S* config,
                        const std::string& prefix = "") {
  JsonFields fields(object, source, prefix);
  ConfigReader reader(&fields);
  config->serialize(&reader);
  fields.finish();
}
// The same, from the fields of an object already being read.
template <typename S>
void read_config_fields(JsonFields* fields, S* config) {
  ConfigReader reader(fields);
  config->serialize(&reader);
  fields->finish();
}

// Every field of `config`, as its field list names them.
template <typename S>
nlohmann::json config_to_json(const S& config) {
  nlohmann::json out = nlohmann::json::object();
  ConfigWriter writer(&out);
  // the writer only reads through the pointers it is given
  const_cast<S&>(config).serialize(&writer);
  return out;
}

// One field that differs between two configs' JSON: its dotted path
// ("detector.miss_rate") and both values (null when absent on that side).
struct ConfigDifference {
  std::string path;
  nlohmann::json here;
  nlohmann::json there;
};
// Every differing leaf of `here` and `there`, in key order; nested objects
// are compared field by field, anything else (arrays included) as a whole.
std::vector<ConfigDifference> config_differences(const nlohmann::json& here, const nlohmann::json& there,
                                                 const std::string& prefix = "");

}  // namespace stegnav
