#include "stegnav/results/sweep_layout.hpp"

#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/results/run_summary.hpp"

namespace stegnav::results {
namespace {

struct Part {
  const char* name;
  bool Components::*flag;
};
constexpr Part kParts[] = {{"sg", &Components::sg}, {"qig", &Components::qig}, {"ofg", &Components::ofg},
                           {"dwm", &Components::dwm}};

nlohmann::json components_json(const Components& c) {
  return {{"sg", c.sg}, {"qig", c.qig}, {"ofg", c.ofg}, {"dwm", c.dwm}};
}

}  // namespace

std::string to_string(const Components& components) {
  std::string text;
  for (const Part& part : kParts) {
    if (components.*part.flag) text += (text.empty() ? "" : "+") + std::string(part.name);
  }
  if (text.empty()) return "none";
  if (components == Components{true, true, true, true}) return "full";
  return text;
}

Components parse_components(const std::string& text) {
  if (text == "none") return {};
  if (text == "full") return {true, true, true, true};
  Components components;
  size_t begin = 0;
  while (true) {
    const size_t end = text.find('+', begin);
    const std::string name = text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    bool known = false;
    for (const Part& part : kParts) {
      if (name != part.name) continue;
      if (components.*part.flag) throw Error(cat("ablation '", text, "': component '", name, "' given twice"));
      components.*part.flag = true;
      known = true;
    }
    if (!known) {
      throw Error(cat("ablation '", text, "': unknown component '", name,
                      "' (expected none, full, or sg, qig, ofg, dwm joined by '+')"));
    }
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  return components;
}

const std::vector<SweepConfig>& sweep_configs() {
  static const std::vector<SweepConfig> configs = {
      {"none", {}, "no scene graph: frontier-only exploration"},
      {"sg", {true, false, false, false}, "3D scene graph with the category prefilter (the paper's baseline)"},
      {"sg+qig", {true, true, false, false}, "+ query-conditioned instance grounding"},
      {"sg+qig+ofg", {true, true, true, false}, "+ occupancy-aware frontier grounding"},
      {"full", {true, true, true, true}, "+ trajectory-aware dual-window memory (STEGNav)"},
  };
  return configs;
}

nlohmann::json to_json(const SweepFile& sweep) {
  nlohmann::json configs = nlohmann::json::array();
  for (const SweepEntry& e : sweep.entries) {
    configs.push_back({{"name", e.config.name},
                       {"description", e.config.description},
                       {"components", components_json(e.config.components)},
                       {"folder", e.folder},
                       {"summary", e.summary}});
  }
  return {{"settings", sweep.settings}, {"configs", configs}};
}

SweepFile write_sweep_json(const std::string& sweep_dir, const nlohmann::json& settings) {
  SweepFile sweep;
  sweep.settings = settings;
  for (const SweepConfig& config : sweep_configs()) {
    SweepEntry entry{config, config.name, nullptr};
    const std::string summary = sweep_dir + "/" + config.name + "/" + kSummaryFile;
    if (std::filesystem::is_regular_file(summary)) entry.summary = read_json_file(summary);
    sweep.entries.push_back(entry);
  }
  write_json_file(sweep_dir + "/" + kSweepFile, to_json(sweep));
  return sweep;
}

SweepFile read_sweep_json(const std::string& sweep_dir) {
  const std::string path = sweep_dir + "/" + kSweepFile;
  const nlohmann::json j = read_json_file(path);
  JsonFields fields(j, path);
  SweepFile sweep;
  fields.read("settings", &sweep.settings);
  nlohmann::json configs;
  if (!fields.has("configs")) throw Error(cat(fields.where("configs"), ": missing"));
  fields.read("configs", &configs);
  fields.finish();
  if (!configs.is_array()) throw Error(cat(fields.where("configs"), ": expected an array"));
  for (size_t i = 0; i < configs.size(); ++i) {
    JsonFields c(configs[i], path, cat("configs[", i, "]"));
    SweepEntry entry;
    c.read("name", &entry.config.name);
    c.read("description", &entry.config.description);
    c.read("folder", &entry.folder);
    nlohmann::json components;
    c.read("components", &components);
    c.read("summary", &entry.summary);
    c.finish();
    try {
      entry.config.components = parse_components(entry.config.name);
    } catch (const Error& e) {
      throw Error(cat(c.where("name"), ": ", e.what()));
    }
    if (entry.folder.empty()) throw Error(cat(c.where("folder"), ": missing"));
    sweep.entries.push_back(entry);
  }
  return sweep;
}

}  // namespace stegnav::results
