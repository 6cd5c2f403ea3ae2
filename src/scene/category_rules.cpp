#include "stegnav/scene/category_rules.hpp"

#include <algorithm>
#include <cctype>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"

namespace stegnav::scene {
namespace {

bool is_word_char(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || (c & 0x80) != 0; }

bool any_contains(const std::string& text, const std::vector<std::string>& keywords) {
  return std::any_of(keywords.begin(), keywords.end(),
                     [&](const std::string& keyword) { return contains_words(text, keyword); });
}

// Checks the keywords of one list; `where` names the rule's field.
void check_keywords(const std::vector<std::string>& keywords, const std::string& where) {
  for (const std::string& keyword : keywords) {
    if (keyword.empty() || keyword == "*") throw Error(cat(where, ": empty keyword"));
    if (ascii_lower(keyword) != keyword) {
      throw Error(cat(where, ": keyword '", keyword, "' must be lower case"));
    }
  }
}

// Reads an optional array of strings.
void read_string_list(JsonFields* fields, const char* key, std::vector<std::string>* out) {
  nlohmann::json value = nlohmann::json::array();
  fields->read(key, &value);
  const bool strings = value.is_array() && std::all_of(value.begin(), value.end(),
                                                       [](const nlohmann::json& v) { return v.is_string(); });
  if (!strings) throw Error(cat(fields->where(key), ": expected an array of strings, got ", value.dump()));
  *out = value.get<std::vector<std::string>>();
}

CategoryRule read_rule(const nlohmann::json& value, const std::string& source, const std::string& prefix) {
  JsonFields fields(value, source, prefix);
  CategoryRule rule;
  if (!fields.has("category")) throw Error(cat(fields.where("category"), ": missing"));
  fields.read("category", &rule.category);
  read_string_list(&fields, "name_any", &rule.name_any);
  read_string_list(&fields, "name_none", &rule.name_none);
  read_string_list(&fields, "catalog_category_any", &rule.catalog_category_any);
  fields.finish();
  return rule;
}

}  // namespace

std::string ascii_lower(std::string text) {
  for (char& c : text) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return text;
}

bool contains_words(const std::string& text, const std::string& keyword) {
  const bool prefix = !keyword.empty() && keyword.back() == '*';
  const std::string word = prefix ? keyword.substr(0, keyword.size() - 1) : keyword;
  if (word.empty()) return false;
  for (size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const size_t end = at + word.size();
    const bool starts_word = at == 0 || !is_word_char(text[at - 1]);
    const bool ends_word = prefix || end == text.size() || !is_word_char(text[end]);
    if (starts_word && ends_word) return true;
  }
  return false;
}

CategoryRules::CategoryRules(std::vector<CategoryRule> rules, std::string source) : rules_(std::move(rules)) {
  for (size_t i = 0; i < rules_.size(); ++i) {
    const CategoryRule& rule = rules_[i];
    const std::string where = cat(source, ": rules[", i, "]");
    if (rule.name_any.empty() && rule.catalog_category_any.empty()) {
      throw Error(cat(where, ": needs name_any or catalog_category_any (it would match every item)"));
    }
    check_keywords(rule.name_any, where + ".name_any");
    check_keywords(rule.name_none, where + ".name_none");
    check_keywords(rule.catalog_category_any, where + ".catalog_category_any");
  }
}

CategoryRules CategoryRules::read_file(const std::string& path) {
  const nlohmann::json root = read_json_file(path);
  JsonFields fields(root, path);
  std::string description;
  fields.read("description", &description);
  nlohmann::json rules_json = nlohmann::json::array();
  fields.read("rules", &rules_json);
  fields.finish();
  if (!rules_json.is_array()) throw Error(cat(fields.where("rules"), ": expected an array"));
  std::vector<CategoryRule> rules;
  for (size_t i = 0; i < rules_json.size(); ++i) {
    rules.push_back(read_rule(rules_json[i], path, cat("rules[", i, "]")));
  }
  return CategoryRules(std::move(rules), path);
}

int CategoryRules::matching_rule(const std::string& item_name, const std::string& catalog_category) const {
  const std::string name = ascii_lower(item_name);
  const std::string group = ascii_lower(catalog_category);
  for (size_t i = 0; i < rules_.size(); ++i) {
    const CategoryRule& rule = rules_[i];
    const auto& groups = rule.catalog_category_any;
    if (!groups.empty() && std::find(groups.begin(), groups.end(), group) == groups.end()) continue;
    if (!rule.name_any.empty() && !any_contains(name, rule.name_any)) continue;
    if (any_contains(name, rule.name_none)) continue;
    return static_cast<int>(i);
  }
  return -1;
}

std::string CategoryRules::category_of(const std::string& item_name,
                                       const std::string& catalog_category) const {
  const int rule = matching_rule(item_name, catalog_category);
  return rule < 0 ? std::string() : rules_[rule].category;
}

}  // namespace stegnav::scene
