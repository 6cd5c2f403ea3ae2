#pragma once
// Benchmark category names: HM3D-Semantics' raw names (lower case, words
// separated by spaces: "coffee table", "tv"), as GOAT-Bench's goals use them,
// and the few that habitat-lab's ObjectNav names otherwise.
#include <string>
#include <string_view>

namespace stegnav::scene {

// The scene category an ObjectNav category's goals have: "tv_monitor" ->
// "tv"; every other name is its own ("chair", "sofa", "bed", "plant", "toilet").
std::string objectnav_scene_category(std::string_view objectnav_category);

}  // namespace stegnav::scene
