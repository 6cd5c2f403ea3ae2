#pragma once
// Every setting of the STEGNav agent, with the paper's appendix values as
// defaults (configs/paper.json spells them all out), and the ablation
// switches of the component study.
#include <string>

#include "stegnav/core/json_fields.hpp"
#include "stegnav/mapping/frontiers.hpp"
#include "stegnav/mapping/grid_planner.hpp"
#include "stegnav/mapping/occupancy_map.hpp"
#include "stegnav/mapping/scene_graph.hpp"

namespace stegnav::agent {

// The cumulative ablation of the paper's Table (component ablation):
//   none        no scene graph: the VLM chooses among frontiers and earlier views
//   sg          + the 3D scene graph with the category prefilter (the baseline)
//   sg+qig      + query-conditioned instance grounding
//   sg+qig+ofg  + occupancy-aware frontier grounding
//   full        + trajectory-aware dual-window memory (STEGNav)
struct Ablation {
  bool scene_graph = true;  // SG
  bool qig = true;          // QIG
  bool ofg = true;          // OFG
  bool dwm = true;          // DWM

  std::string name() const;  // one of the five names, or "custom(...)"
  bool operator==(const Ablation& o) const {
    return scene_graph == o.scene_graph && qig == o.qig && ofg == o.ofg && dwm == o.dwm;
  }
};
// Throws stegnav::Error listing the five names for another one.
Ablation parse_ablation(const std::string& name);
const char* const kAblationNames[] = {"none", "sg", "sg+qig", "sg+qig+ofg", "full"};

struct StegnavConfig {
  // data files; a relative path is under the data root (core/data_paths.hpp)
  std::string prompts_dir = "configs/prompts";  // the five template files
  std::string room_priors_path = "configs/priors/room_categories.json";  // which rooms hold which categories
  Ablation ablation;                            // default: full
  // perception: seven RGB-D views a high-level step
  int views_per_step = 7;           // the current heading and six more, >= 1
  double view_spacing_deg = 40.0;   // between consecutive views, in (0, 360)
  // step budget B = max(min_budget, floor(budget_sqrt_factor * sqrt(A)))
  int min_budget = 50;              // >= 1
  double budget_sqrt_factor = 2.0;  // > 0
  // scene-graph nodes seen fewer times than this are left out of the
  // prompts (most single sightings are detector false positives;
  // docs/mapping.md measures it), >= 1
  int min_node_observations = 2;
  // QIG
  int prefilter_max_nodes = 20;     // the category prefilter keeps at most this many, >= 1
  int grounding_max_candidates = 10;  // appearance pre-rank keeps at most this many for prompt 2, >= 1
  int query_edges = 5;              // the top grounded instances become query edges, >= 1
  double rerank_min_gain = 0.05;    // same-class re-ranking changes the node only for this gain, >= 0
  // OFG
  int max_frontier_anchors = 3;     // semantic anchors a frontier, >= 0
  double anchor_radius_m = 2.5;     // ... within this of the frontier, > 0
  double visited_radius_m = 1.0;    // a trajectory within this of a frontier marks it visited, > 0
  // DWM
  int short_term_window = 20;       // W_st, >= 1
  int long_term_window = 8;         // W_lt, >= 1
  double verify_distance_m = 0.8;   // delta: terminal distance to the node for an anchor, > 0
  double accept_similarity = 0.92;  // rho accept, in [0, 1]
  double reject_similarity = 0.70;  // rho reject, in [0, accept]
  double association_radius_m = 0.6;  // live same-class nodes within this are one, > 0
  // execution
  double object_horizon_m = 1.0;    // motion horizon toward an object (GOAT and HM3D: 1.0), > 0
  double frontier_horizon_m = 1.0;  // ... toward a frontier (GOAT 1.0, HM3D 1.8), > 0
  int object_commit_segments = 6;   // an object commitment lasts at most this many segments, >= 1
  double arrive_distance_m = 0.6;   // an object goal is reached within this of its projected cell, > 0
  double goal_projection_max_m = 3.0;  // goals farther than this from the island are unreachable, > 0
  int verify_last_steps = 5;        // stop verification uses at most this many latest steps, >= 1
  int verify_max_images = 8;        // ... and at most this many views, >= 1
  double heading_tolerance_deg = 20.0;  // turn until the waypoint is within this of the heading, > 0
  int max_evidence_views = 7;       // earlier views offered as Image goals, >= 0
  int max_relation_images = 4;      // object crops chosen by greedy edge coverage, >= 0
  // maps
  mapping::OccupancyMapConfig occupancy;
  mapping::GridPlannerConfig planner;
  mapping::FrontierConfig frontiers;
  mapping::SceneGraphConfig scene_graph;

  // Throws stegnav::Error naming `where` and the bad field.
  void validate(const std::string& where) const;
  // The field list: read, written and compared through it (core/config_fields.hpp).
  template <typename Archive>
  void serialize(Archive* a) {
    a->field("prompts_dir", &prompts_dir);
    a->field("room_priors_path", &room_priors_path);
    a->field("views_per_step", &views_per_step);
    a->field("view_spacing_deg", &view_spacing_deg);
    a->field("min_budget", &min_budget);
    a->field("budget_sqrt_factor", &budget_sqrt_factor);
    a->field("min_node_observations", &min_node_observations);
    a->field("prefilter_max_nodes", &prefilter_max_nodes);
    a->field("grounding_max_candidates", &grounding_max_candidates);
    a->field("query_edges", &query_edges);
    a->field("rerank_min_gain", &rerank_min_gain);
    a->field("max_frontier_anchors", &max_frontier_anchors);
    a->field("anchor_radius_m", &anchor_radius_m);
    a->field("visited_radius_m", &visited_radius_m);
    a->field("short_term_window", &short_term_window);
    a->field("long_term_window", &long_term_window);
    a->field("verify_distance_m", &verify_distance_m);
    a->field("accept_similarity", &accept_similarity);
    a->field("reject_similarity", &reject_similarity);
    a->field("association_radius_m", &association_radius_m);
    a->field("object_horizon_m", &object_horizon_m);
    a->field("frontier_horizon_m", &frontier_horizon_m);
    a->field("object_commit_segments", &object_commit_segments);
    a->field("arrive_distance_m", &arrive_distance_m);
    a->field("goal_projection_max_m", &goal_projection_max_m);
    a->field("verify_last_steps", &verify_last_steps);
    a->field("verify_max_images", &verify_max_images);
    a->field("heading_tolerance_deg", &heading_tolerance_deg);
    a->field("max_evidence_views", &max_evidence_views);
    a->field("max_relation_images", &max_relation_images);
    a->section("occupancy", &occupancy);
    a->section("planner", &planner);
    a->section("frontiers", &frontiers);
    a->section("scene_graph", &scene_graph);
    a->field_as(
        "ablation", &ablation, [](const Ablation& v) { return v.name(); },
        [](const std::string& name) { return parse_ablation(name); });
  }
};

// B = max(min_budget, floor(budget_sqrt_factor * sqrt(A))), A the horizontal
// area of the scene's bounding box (in square metres).
int step_budget(const StegnavConfig& config, double scene_area_m2);

// Reads the fields of `fields` over the defaults; unknown keys are errors.
StegnavConfig read_stegnav_config(JsonFields fields);

}  // namespace stegnav::agent
