#include "stegnav/core/config_fields.hpp"

#include <set>
#include <nlohmann/json.hpp>

namespace stegnav {

std::vector<ConfigDifference> config_differences(const nlohmann::json& here, const nlohmann::json& there,
                                                 const std::string& prefix) {
  std::vector<ConfigDifference> out;
  if (here.is_object() && there.is_object()) {
    std::set<std::string> keys;
    for (auto it = here.begin(); it != here.end(); ++it) keys.insert(it.key());
    for (auto it = there.begin(); it != there.end(); ++it) keys.insert(it.key());
    for (const std::string& key : keys) {
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      const auto a = here.find(key);
      const auto b = there.find(key);
      const nlohmann::json none;
      std::vector<ConfigDifference> nested =
          config_differences(a == here.end() ? none : *a, b == there.end() ? none : *b, path);
      out.insert(out.end(), nested.begin(), nested.end());
    }
    return out;
  }
  if (here != there) out.push_back({prefix, here, there});
  return out;
}

}  // namespace stegnav
