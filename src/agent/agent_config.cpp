#include "stegnav/agent/agent_config.hpp"

#include <algorithm>
#include <cmath>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/error.hpp"

namespace stegnav::agent {

std::string Ablation::name() const {
  if (!scene_graph && !qig && !ofg && !dwm) return "none";
  if (scene_graph && !qig && !ofg && !dwm) return "sg";
  if (scene_graph && qig && !ofg && !dwm) return "sg+qig";
  if (scene_graph && qig && ofg && !dwm) return "sg+qig+ofg";
  if (scene_graph && qig && ofg && dwm) return "full";
  return cat("custom(sg=", scene_graph, ",qig=", qig, ",ofg=", ofg, ",dwm=", dwm, ")");
}

Ablation parse_ablation(const std::string& name) {
  if (name == "none") return Ablation{false, false, false, false};
  if (name == "sg") return Ablation{true, false, false, false};
  if (name == "sg+qig") return Ablation{true, true, false, false};
  if (name == "sg+qig+ofg") return Ablation{true, true, true, false};
  if (name == "full") return Ablation{true, true, true, true};
  throw Error(cat("unknown ablation '", name, "' (none, sg, sg+qig, sg+qig+ofg or full)"));
}

void StegnavConfig::validate(const std::string& where) const {
  auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(views_per_step >= 1, "views_per_step", views_per_step, ">= 1");
  require(view_spacing_deg > 0 && view_spacing_deg < 360, "view_spacing_deg", view_spacing_deg, "in (0, 360)");
  require(min_budget >= 1, "min_budget", min_budget, ">= 1");
  require(budget_sqrt_factor > 0, "budget_sqrt_factor", budget_sqrt_factor, "> 0");
  require(min_node_observations >= 1, "min_node_observations", min_node_observations, ">= 1");
  require(prefilter_max_nodes >= 1, "prefilter_max_nodes", prefilter_max_nodes, ">= 1");
  require(grounding_max_candidates >= 1, "grounding_max_candidates", grounding_max_candidates, ">= 1");
  require(query_edges >= 1, "query_edges", query_edges, ">= 1");
  require(rerank_min_gain >= 0, "rerank_min_gain", rerank_min_gain, ">= 0");
  require(max_frontier_anchors >= 0, "max_frontier_anchors", max_frontier_anchors, ">= 0");
  require(anchor_radius_m > 0, "anchor_radius_m", anchor_radius_m, "> 0");
  require(visited_radius_m > 0, "visited_radius_m", visited_radius_m, "> 0");
  require(short_term_window >= 1, "short_term_window", short_term_window, ">= 1");
  require(long_term_window >= 1, "long_term_window", long_term_window, ">= 1");
  require(verify_distance_m > 0, "verify_distance_m", verify_distance_m, "> 0");
  require(accept_similarity >= 0 && accept_similarity <= 1, "accept_similarity", accept_similarity, "in [0, 1]");
  require(reject_similarity >= 0 && reject_similarity <= accept_similarity, "reject_similarity",
          reject_similarity, "in [0, accept_similarity]");
  require(association_radius_m > 0, "association_radius_m", association_radius_m, "> 0");
  require(object_horizon_m > 0, "object_horizon_m", object_horizon_m, "> 0");
  require(frontier_horizon_m > 0, "frontier_horizon_m", frontier_horizon_m, "> 0");
  require(object_commit_segments >= 1, "object_commit_segments", object_commit_segments, ">= 1");
  require(arrive_distance_m > 0, "arrive_distance_m", arrive_distance_m, "> 0");
  require(goal_projection_max_m > 0, "goal_projection_max_m", goal_projection_max_m, "> 0");
  require(verify_last_steps >= 1, "verify_last_steps", verify_last_steps, ">= 1");
  require(verify_max_images >= 1, "verify_max_images", verify_max_images, ">= 1");
  require(heading_tolerance_deg > 0, "heading_tolerance_deg", heading_tolerance_deg, "> 0");
  require(max_evidence_views >= 0, "max_evidence_views", max_evidence_views, ">= 0");
  require(max_relation_images >= 0, "max_relation_images", max_relation_images, ">= 0");
  // the nested sections, named as their own readers name them
  const std::string dot = where.find(": ") == std::string::npos ? ": " : ".";
  occupancy.validate(cat(where, dot, "occupancy"));
  planner.validate(cat(where, dot, "planner"));
  frontiers.validate(cat(where, dot, "frontiers"));
  scene_graph.validate(cat(where, dot, "scene_graph"));
}

StegnavConfig read_stegnav_config(JsonFields f) {
  StegnavConfig c;
  read_config_fields(&f, &c);
  c.validate(f.section());
  return c;
}

int step_budget(const StegnavConfig& config, double scene_area_m2) {
  const double area = std::max(0.0, scene_area_m2);
  return std::max(config.min_budget, static_cast<int>(std::floor(config.budget_sqrt_factor * std::sqrt(area))));
}

}  // namespace stegnav::agent
