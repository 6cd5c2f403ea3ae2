#pragma once
// Where a split's files are: GOAT-Bench's and habitat-lab's layout is a
// folder holding content/<scene>.json.gz (plain .json accepted too), with
// generated image goals beside them in content/<scene>/images/.
#include <string>
#include <vector>

namespace stegnav::dataset {

// The episode files a path names: one file as it is, or every
// content/*.json[.gz] of a split folder, sorted by name. Throws
// stegnav::Error naming the path when it does not exist or holds none.
std::vector<std::string> episode_files(const std::string& path);

// "<dir>/content/<scene>.json.gz".
std::string content_file_path(const std::string& split_dir, const std::string& scene);
// The scene's name in content/: the file name without .json or .json.gz.
std::string content_scene_name(const std::string& file_path);

// The render mesh an episode's scene_id names, looked up under scenes_dir:
// scenes_dir/scene_id, then the id without its first component
// ("hm3d/val/00800-X/X.basis.glb" -> "val/00800-X/..."), then its last two
// components ("00800-X/X.basis.glb"); each also with ".basis.glb" as ".glb".
// Throws stegnav::Error listing the paths tried when none exists.
std::string resolve_scene_mesh(const std::string& scenes_dir, const std::string& scene_id);

}  // namespace stegnav::dataset
