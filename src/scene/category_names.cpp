#include "stegnav/scene/category_names.hpp"

namespace stegnav::scene {

std::string objectnav_scene_category(std::string_view objectnav_category) {
  if (objectnav_category == "tv_monitor") return "tv";
  return std::string(objectnav_category);
}

}  // namespace stegnav::scene
