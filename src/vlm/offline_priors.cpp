#include "stegnav/vlm/offline_priors.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "stegnav/core/sha256.hpp"

namespace stegnav::vlm {
namespace {

// "look_alikes": [["a", "b", ...], ...]
void read_look_alikes(JsonFields* fields, ReasonerPriors* priors) {
  nlohmann::json raw = nlohmann::json::array();
  fields->read("look_alikes", &raw);
  if (!raw.is_array()) throw Error(cat(fields->where("look_alikes"), ": expected an array of arrays"));
  for (size_t g = 0; g < raw.size(); ++g) {
    const std::string where = cat(fields->where("look_alikes"), "[", g, "]");
    const nlohmann::json& group = raw[g];
    if (!group.is_array() || group.size() < 2) {
      throw Error(cat(where, ": expected an array of at least two categories, got ", group.dump()));
    }
    std::set<std::string> names;
    for (const nlohmann::json& name : group) {
      if (!name.is_string() || name.get<std::string>().empty()) {
        throw Error(cat(where, ": expected category names, got ", name.dump()));
      }
      names.insert(name.get<std::string>());
    }
    priors->look_alikes.push_back(std::move(names));
  }
}

// "co_occurrence": {"a": {"b": w, ...}, ...}
void read_co_occurrence(JsonFields* fields, ReasonerPriors* priors) {
  nlohmann::json raw = nlohmann::json::object();
  fields->read("co_occurrence", &raw);
  JsonFields table = fields->object("co_occurrence");
  for (auto a = raw.begin(); a != raw.end(); ++a) {
    JsonFields row = table.object(a.key().c_str());
    for (auto b = a->begin(); b != a->end(); ++b) {
      double w = 0.0;
      row.read(b.key().c_str(), &w, [](double v) { return v >= 0.0 && v <= 1.0; }, "in [0, 1]");
      priors->co_occurrence[a.key()][b.key()] = w;
    }
    row.finish();
  }
  table.finish();
}

// "colours": [{"name": ..., "hue_min_deg": ..., ...}, ...]
void read_colours(JsonFields* fields, ReasonerPriors* priors) {
  nlohmann::json raw = nlohmann::json::array();
  fields->read("colours", &raw);
  if (!raw.is_array() || raw.empty()) {
    throw Error(cat(fields->where("colours"), ": expected a non-empty array of colour rules"));
  }
  const std::string path = fields->where("colours").substr(fields->source().size() + 2);
  for (size_t i = 0; i < raw.size(); ++i) {
    JsonFields entry(raw[i], fields->source(), cat(path, "[", i, "]"));
    ColourRule rule;
    const auto hue = [](double v) { return v >= 0.0 && v <= 360.0; };
    const auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
    if (!entry.has("name")) throw Error(cat(entry.where("name"), ": missing"));
    entry.read("name", &rule.name, [](const std::string& v) { return !v.empty(); }, "non-empty");
    entry.read("hue_min_deg", &rule.hue_min_deg, hue, "in [0, 360]");
    entry.read("hue_max_deg", &rule.hue_max_deg, hue, "in [0, 360]");
    entry.read("saturation_min", &rule.saturation_min, unit, "in [0, 1]");
    entry.read("saturation_max", &rule.saturation_max, unit, "in [0, 1]");
    entry.read("value_min", &rule.value_min, unit, "in [0, 1]");
    entry.read("value_max", &rule.value_max, unit, "in [0, 1]");
    entry.finish();
    priors->colours.push_back(rule);
  }
}

}  // namespace

bool ColourRule::holds(double hue_deg, double saturation, double value) const {
  const bool hue_in = hue_min_deg <= hue_max_deg ? hue_deg >= hue_min_deg && hue_deg < hue_max_deg
                                                 : hue_deg >= hue_min_deg || hue_deg < hue_max_deg;
  return hue_in && saturation >= saturation_min && saturation <= saturation_max && value >= value_min &&
         value <= value_max;
}

bool ReasonerPriors::look_alike(const std::string& a, const std::string& b) const {
  if (a == b) return false;
  return std::any_of(look_alikes.begin(), look_alikes.end(),
                     [&](const std::set<std::string>& g) { return g.count(a) > 0 && g.count(b) > 0; });
}

double ReasonerPriors::co_occurs(const std::string& a, const std::string& b) const {
  const auto one_way = [this](const std::string& x, const std::string& y) {
    const auto row = co_occurrence.find(x);
    if (row == co_occurrence.end()) return 0.0;
    const auto entry = row->second.find(y);
    return entry == row->second.end() ? 0.0 : entry->second;
  };
  return std::max(one_way(a, b), one_way(b, a));
}

std::string ReasonerPriors::colour_name(double hue_deg, double saturation, double value) const {
  for (const ColourRule& rule : colours) {
    if (rule.holds(hue_deg, saturation, value)) return rule.name;
  }
  return "";
}

std::set<std::string> ReasonerPriors::colour_names() const {
  std::set<std::string> names;
  for (const ColourRule& rule : colours) names.insert(rule.name);
  return names;
}

std::set<std::string> ReasonerPriors::categories() const {
  std::set<std::string> names;
  for (const auto& group : look_alikes) names.insert(group.begin(), group.end());
  for (const auto& [a, row] : co_occurrence) {
    names.insert(a);
    for (const auto& entry : row) names.insert(entry.first);
  }
  return names;
}

ReasonerPriors read_reasoner_priors(JsonFields fields) {
  ReasonerPriors priors;
  std::string description;
  fields.read("description", &description);
  read_look_alikes(&fields, &priors);
  read_co_occurrence(&fields, &priors);
  read_colours(&fields, &priors);
  fields.finish();
  return priors;
}

ReasonerPriors read_reasoner_priors_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(cat(path, ": cannot open file"));
  std::stringstream bytes;
  bytes << in.rdbuf();
  const nlohmann::json file = read_json_file(path);
  ReasonerPriors priors = read_reasoner_priors(JsonFields(file, path));
  priors.sha256 = sha256_hex(bytes.str());
  return priors;
}

}  // namespace stegnav::vlm
