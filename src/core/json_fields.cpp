#include "stegnav/core/json_fields.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/atomic_file.hpp"

#include <fstream>
#include <sstream>

namespace stegnav {

const nlohmann::json JsonFields::kEmptyObject = nlohmann::json::object();

nlohmann::json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open file"));
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(cat(path, ": invalid JSON at byte ", e.byte, ": ", e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // a number beyond a double (nlohmann's error 406, e.g. 1e999)
    throw Error(cat(path, ": invalid JSON: ", e.what()));
  }
}

void write_json_file(const std::string& path, const nlohmann::json& value) {
  write_file_atomically(path, value.dump(2) + "\n", "JSON");
}

JsonFields::JsonFields(const nlohmann::json& object, std::string source, std::string prefix)
    : node_(object.is_null() ? kEmptyObject : object, std::move(source), "", std::move(prefix)) {
  if (!node_.json().is_object()) node_.fail_type("an object");
}

std::string JsonFields::where(const std::string& key) const {
  return cat(node_.source(), ": ", node_.path().empty() ? key : node_.path() + "." + key);
}

std::string JsonFields::section() const {
  return node_.path().empty() ? node_.source() : cat(node_.source(), ": ", node_.path());
}

const nlohmann::json* JsonFields::take(const char* key) {
  seen_.insert(key);
  const auto it = node_.json().find(key);
  return it == node_.json().end() ? nullptr : &*it;
}

JsonFields JsonFields::object(const char* key) {
  const nlohmann::json* field = take(key);
  const std::string path = node_.path().empty() ? std::string(key) : node_.path() + "." + key;
  return JsonFields(field == nullptr ? kEmptyObject : *field, node_.source(), path);
}

void JsonFields::finish() const {
  for (auto it = node_.json().begin(); it != node_.json().end(); ++it) {
    if (seen_.count(it.key()) == 0) throw Error(cat(where(it.key()), ": unknown field"));
  }
}

}  // namespace stegnav
