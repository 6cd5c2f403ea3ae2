#pragma once
// Mapping catalog items to benchmark categories with rules read from a data
// file (configs/catalog_categories.json):
//   { "description": "...",
//     "rules": [ { "category": "nightstand", "name_any": ["bedside table"] },
//                { "category": "", "catalog_category_any": ["exterior"] }, ... ] }
// A rule matches an item when
//  - name_any is absent or one of its keywords occurs in the lower-cased item
//    name as whole words ("bed" matches "bunk bed", not "bedside table"); a
//    keyword ending in '*' matches any word starting with it ("plant*" also
//    matches "plants");
//  - no keyword of name_none occurs in the name (same matching);
//  - catalog_category_any is absent or holds the lower-cased catalog category.
// A rule needs name_any or catalog_category_any. The first matching rule
// gives the category; "" means unmapped. Items no rule matches are unmapped.
// Fields other than these are errors naming the file and field.
#include <string>
#include <vector>

namespace stegnav::scene {

struct CategoryRule {
  std::string category;                       // benchmark category; "" = unmapped
  std::vector<std::string> name_any;          // lower-case keywords; empty = any name
  std::vector<std::string> name_none;         // lower-case keywords that veto the rule
  std::vector<std::string> catalog_category_any;  // lower-case catalog categories; empty = any
};

class CategoryRules {
 public:
  CategoryRules() = default;
  // Throws stegnav::Error for a rule with neither name_any nor
  // catalog_category_any, or a keyword that is empty or not lower case.
  explicit CategoryRules(std::vector<CategoryRule> rules, std::string source = "category rules");
  // Reads the JSON file strictly (see the top of this file).
  static CategoryRules read_file(const std::string& path);

  // The benchmark category of an item, "" when unmapped.
  std::string category_of(const std::string& item_name, const std::string& catalog_category) const;
  // The index of the first matching rule, -1 when none matches.
  int matching_rule(const std::string& item_name, const std::string& catalog_category) const;

  const std::vector<CategoryRule>& rules() const { return rules_; }

 private:
  std::vector<CategoryRule> rules_;
};

// Lower-cases ASCII letters (other bytes, e.g. UTF-8, are kept).
std::string ascii_lower(std::string text);
// True when `keyword` occurs in `text` as whole words, or as a word prefix
// when it ends in '*'. Both are expected lower case.
bool contains_words(const std::string& text, const std::string& keyword);

}  // namespace stegnav::scene
