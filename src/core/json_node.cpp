#include "stegnav/core/json_node.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace stegnav {

std::string shown_json(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

JsonNode::JsonNode(const nlohmann::json& value, std::string source, std::string context, std::string path)
    : value_(value), source_(std::move(source)), context_(std::move(context)), path_(std::move(path)) {}

void JsonNode::fail(const std::string& problem) const {
  throw Error(cat(source_, ": ", context_, path_.empty() ? std::string("top level") : path_, ": ", problem));
}

void JsonNode::fail_type(const char* expected) const { fail(cat("expected ", expected, ", got ", shown_json(value_))); }

JsonNode JsonNode::member(const char* key) const {
  static const nlohmann::json kNull;
  const std::string path = path_.empty() ? std::string(key) : path_ + "." + key;
  const auto it = value_.is_object() ? value_.find(key) : value_.end();
  return JsonNode(it == value_.end() ? kNull : *it, source_, context_, path);
}

JsonNode JsonNode::at(const char* key) const {
  if (!value_.is_object()) fail_type("an object");
  const auto it = value_.find(key);
  const std::string path = path_.empty() ? std::string(key) : path_ + "." + key;
  if (it == value_.end()) JsonNode(value_, source_, context_, path).fail("missing field");
  return JsonNode(*it, source_, context_, path);
}

std::optional<JsonNode> JsonNode::find(const char* key) const {
  if (!value_.is_object()) fail_type("an object");
  const auto it = value_.find(key);
  if (it == value_.end() || it->is_null()) return std::nullopt;
  return JsonNode(*it, source_, context_, path_.empty() ? std::string(key) : path_ + "." + key);
}

size_t JsonNode::array_size() const {
  if (!value_.is_array()) fail_type("an array");
  return value_.size();
}

void JsonNode::expect_size(size_t size) const {
  if (array_size() != size) fail(cat("expected ", size, " elements, got ", value_.size()));
}

JsonNode JsonNode::element(size_t index) const {
  if (index >= array_size()) fail(cat("has no element ", index));
  return JsonNode(value_[index], source_, context_, cat(path_, "[", index, "]"));
}

std::vector<std::pair<std::string, JsonNode>> JsonNode::members() const {
  if (!value_.is_object()) fail_type("an object");
  std::vector<std::pair<std::string, JsonNode>> members;
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    members.emplace_back(it.key(), JsonNode(it.value(), source_, context_, cat(path_, "[\"", it.key(), "\"]")));
  }
  return members;
}

double JsonNode::number() const {
  if (!value_.is_number()) fail_type("a number");
  const double value = value_.get<double>();
  if (!std::isfinite(value)) fail_type("a finite number");
  return value;
}

int JsonNode::integer() const {
  if (!value_.is_number_integer()) fail_type("an integer");
  const auto value = value_.get<long long>();
  if (value < -2147483647LL || value > 2147483647LL) fail("integer out of range");
  return static_cast<int>(value);
}

std::string JsonNode::string() const {
  if (!value_.is_string()) fail_type("a string");
  return value_.get<std::string>();
}

Vec3f JsonNode::vec3() const {
  expect_size(3);
  Vec3f v;
  for (size_t i = 0; i < 3; ++i) {
    const double value = element(i).number();
    // beyond a float the conversion is undefined (in practice an infinite position)
    if (std::abs(value) > std::numeric_limits<float>::max()) element(i).fail("out of the range of a 32-bit float");
    v[static_cast<Eigen::Index>(i)] = static_cast<float>(value);
  }
  return v;
}

QuatXyzw JsonNode::quat() const {
  expect_size(4);
  QuatXyzw q{};
  double norm2 = 0.0;
  for (size_t i = 0; i < 4; ++i) {
    q[i] = element(i).number();
    norm2 += q[i] * q[i];
  }
  if (std::abs(norm2 - 1.0) > 0.01) fail(cat("not a unit quaternion [x, y, z, w] (norm ", std::sqrt(norm2), ")"));
  return q;
}

std::vector<std::string> JsonNode::strings() const {
  std::vector<std::string> values;
  for (size_t i = 0; i < array_size(); ++i) values.push_back(element(i).string());
  return values;
}

JsonNode JsonNode::within(std::string context, std::string path) const {
  return JsonNode(value_, source_, std::move(context), std::move(path));
}

double round5(double value) { return std::round(value * 1e5) / 1e5; }

nlohmann::json vec3_json(const Vec3f& v) { return {round5(v.x()), round5(v.y()), round5(v.z())}; }

nlohmann::json quat_json(const QuatXyzw& q) { return {round5(q[0]), round5(q[1]), round5(q[2]), round5(q[3])}; }

}  // namespace stegnav
