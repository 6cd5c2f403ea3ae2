#include "stegnav/dataset/split_layout.hpp"

#include <algorithm>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "stegnav/core/error.hpp"
#include "stegnav/core/strings.hpp"

namespace stegnav::dataset {
namespace {

namespace fs = std::filesystem;

bool is_episode_file(const fs::path& path) {
  const std::string name = path.filename().string();
  return ends_with(name, ".json.gz") || ends_with(name, ".json");
}

// "a//b/c" -> {"a", "b", "c"}
std::vector<std::string> components(const std::string& path) {
  std::vector<std::string> parts;
  size_t begin = 0;
  while (begin <= path.size()) {
    const size_t slash = std::min(path.find('/', begin), path.size());
    if (slash > begin) parts.push_back(path.substr(begin, slash - begin));
    begin = slash + 1;
  }
  return parts;
}

std::string join(const std::vector<std::string>& parts, size_t first) {
  std::string path;
  for (size_t i = first; i < parts.size(); ++i) path += (path.empty() ? "" : "/") + parts[i];
  return path;
}

}  // namespace

std::vector<std::string> episode_files(const std::string& path) {
  std::error_code error;
  if (fs::is_regular_file(path, error)) return {path};
  if (!fs::is_directory(path, error)) throw Error(cat(path, ": no such file or folder"));
  const fs::path content = fs::path(path) / "content";
  if (!fs::is_directory(content, error)) {
    throw Error(cat(path, ": not a split folder (no content/ inside; GOAT-Bench's layout is content/<scene>.json.gz)"));
  }
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(content, error)) {
    if (entry.is_regular_file() && is_episode_file(entry.path())) files.push_back(entry.path().string());
  }
  if (error) throw Error(cat(content.string(), ": cannot list: ", error.message()));
  if (files.empty()) throw Error(cat(content.string(), ": no episode files (*.json.gz or *.json)"));
  std::sort(files.begin(), files.end());
  return files;
}

std::string content_file_path(const std::string& split_dir, const std::string& scene) {
  return (fs::path(split_dir) / "content" / (scene + ".json.gz")).string();
}

std::string content_scene_name(const std::string& file_path) {
  std::string name = fs::path(file_path).filename().string();
  for (const char* tail : {".json.gz", ".json"}) {
    if (ends_with(name, tail)) return name.substr(0, name.size() - std::string(tail).size());
  }
  return name;
}

std::string resolve_scene_mesh(const std::string& scenes_dir, const std::string& scene_id) {
  const std::vector<std::string> parts = components(scene_id);
  std::vector<std::string> relative = {join(parts, 0)};
  if (parts.size() > 1) relative.push_back(join(parts, 1));
  if (parts.size() > 2) relative.push_back(join(parts, parts.size() - 2));
  std::vector<std::string> tried;
  for (const std::string& candidate : relative) {
    std::vector<std::string> names = {candidate};
    if (ends_with(candidate, ".basis.glb")) names.push_back(candidate.substr(0, candidate.size() - 10) + ".glb");
    for (const std::string& name : names) {
      const std::string path = (fs::path(scenes_dir) / name).string();
      std::error_code error;
      if (fs::is_regular_file(path, error)) return path;
      if (std::find(tried.begin(), tried.end(), path) == tried.end()) tried.push_back(path);
    }
  }
  std::string list;
  for (const std::string& path : tried) list += (list.empty() ? "" : ", ") + path;
  throw Error(cat("scene_id \"", scene_id, "\": no mesh found under ", scenes_dir, " (tried ", list, ")"));
}

}  // namespace stegnav::dataset
