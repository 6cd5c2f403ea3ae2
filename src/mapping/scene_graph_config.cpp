#include "stegnav/mapping/scene_graph.hpp"

#include "stegnav/core/config_fields.hpp"

namespace stegnav::mapping {

void SceneGraphConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  const auto unit = [](float v) { return v >= 0.0f && v <= 1.0f; };
  projection.validate(cat(where, ": projection"));
  require(unit(min_confidence), "min_confidence", min_confidence, "in [0, 1]");
  require(min_points >= 1, "min_points", min_points, ">= 1");
  require(association_radius_m > 0.0f, "association_radius_m", association_radius_m, "> 0");
  require(box_margin_m >= 0.0f, "box_margin_m", box_margin_m, ">= 0");
  require(unit(min_overlap), "min_overlap", min_overlap, "in [0, 1]");
  require(unit(appearance_weight), "appearance_weight", appearance_weight, "in [0, 1]");
  require(unit(min_score), "min_score", min_score, "in [0, 1]");
  require(cross_category_min_iou >= 0.0f, "cross_category_min_iou", cross_category_min_iou, ">= 0");
  require(merge_every_steps >= 0, "merge_every_steps", merge_every_steps, ">= 0");
  require(unit(merge_min_overlap), "merge_min_overlap", merge_min_overlap, "in [0, 1]");
  require(unit(merge_min_similarity), "merge_min_similarity", merge_min_similarity, "in [0, 1]");
  require(edge_radius_m > 0.0f, "edge_radius_m", edge_radius_m, "> 0");
  require(unit(crop_padding), "crop_padding", crop_padding, "in [0, 1]");
}

SceneGraphConfig read_scene_graph_config(JsonFields fields) {
  SceneGraphConfig c;
  read_config_fields(&fields, &c);
  c.validate(fields.section());
  return c;
}

}  // namespace stegnav::mapping
