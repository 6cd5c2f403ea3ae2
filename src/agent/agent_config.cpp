#include "stegnav/agent/agent_config.hpp"

#include <algorithm>
#include <cmath>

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
}

StegnavConfig read_stegnav_config(JsonFields f) {
  StegnavConfig c;
  f.read("prompts_dir", &c.prompts_dir);
  if (f.has("ablation")) {
    std::string name;
    f.read("ablation", &name);
    try {
      c.ablation = parse_ablation(name);
    } catch (const Error& e) {
      throw Error(cat(f.where("ablation"), ": ", e.what()));
    }
  }
  f.read("views_per_step", &c.views_per_step);
  f.read("view_spacing_deg", &c.view_spacing_deg);
  f.read("min_budget", &c.min_budget);
  f.read("budget_sqrt_factor", &c.budget_sqrt_factor);
  f.read("min_node_observations", &c.min_node_observations);
  f.read("prefilter_max_nodes", &c.prefilter_max_nodes);
  f.read("grounding_max_candidates", &c.grounding_max_candidates);
  f.read("query_edges", &c.query_edges);
  f.read("rerank_min_gain", &c.rerank_min_gain);
  f.read("max_frontier_anchors", &c.max_frontier_anchors);
  f.read("anchor_radius_m", &c.anchor_radius_m);
  f.read("visited_radius_m", &c.visited_radius_m);
  f.read("short_term_window", &c.short_term_window);
  f.read("long_term_window", &c.long_term_window);
  f.read("verify_distance_m", &c.verify_distance_m);
  f.read("accept_similarity", &c.accept_similarity);
  f.read("reject_similarity", &c.reject_similarity);
  f.read("association_radius_m", &c.association_radius_m);
  f.read("object_horizon_m", &c.object_horizon_m);
  f.read("frontier_horizon_m", &c.frontier_horizon_m);
  f.read("object_commit_segments", &c.object_commit_segments);
  f.read("arrive_distance_m", &c.arrive_distance_m);
  f.read("goal_projection_max_m", &c.goal_projection_max_m);
  f.read("verify_last_steps", &c.verify_last_steps);
  f.read("verify_max_images", &c.verify_max_images);
  f.read("heading_tolerance_deg", &c.heading_tolerance_deg);
  f.read("max_evidence_views", &c.max_evidence_views);
  f.read("max_relation_images", &c.max_relation_images);
  if (f.has("occupancy")) c.occupancy = mapping::read_occupancy_map_config(f.object("occupancy"));
  if (f.has("planner")) c.planner = mapping::read_grid_planner_config(f.object("planner"));
  if (f.has("frontiers")) c.frontiers = mapping::read_frontier_config(f.object("frontiers"));
  if (f.has("scene_graph")) c.scene_graph = mapping::read_scene_graph_config(f.object("scene_graph"));
  f.finish();
  c.validate(f.section());
  return c;
}

int step_budget(const StegnavConfig& config, double scene_area_m2) {
  const double area = std::max(0.0, scene_area_m2);
  return std::max(config.min_budget, static_cast<int>(std::floor(config.budget_sqrt_factor * std::sqrt(area))));
}

}  // namespace stegnav::agent
