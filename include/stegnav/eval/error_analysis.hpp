#pragma once
// The primary cause of a failed subtask, among the paper's five (Sec.
// "Error Analysis"), decided after the fact with ground truth the agent
// never saw. The decision procedure (docs/evaluation.md, "Error analysis"):
//
//  1. the episode crashed in this subtask          -> execution or stopping
//  2. the agent stopped:
//     a. at (the view points of) a node that really is a target instance,
//        but too far from its view points            -> execution or stopping
//     b. at a node of the target category that is another instance
//        (an instance query)                        -> same-category instance confusion
//     c. at anything else (wrong category, no node) -> target grounding
//  3. the agent did not stop (budget or actions ran out):
//     a. a target instance was seen or reached in an earlier subtask of the
//        episode and the agent did not go back to it -> memory recall
//     b. a target instance was seen in this subtask:
//        - the agent headed for it at some decision -> execution or stopping
//        - an instance of the category that is not the target was chosen
//                                                    -> same-category instance confusion
//        - otherwise                                 -> target grounding
//     c. no target instance was ever seen            -> inefficient exploration
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "stegnav/core/geometry.hpp"
#include "stegnav/results/subtask_result.hpp"

namespace stegnav::eval {

struct FailureEvidence {
  bool crashed = false;
  bool called_stop = false;
  bool instance_query = false;             // description or image
  std::set<std::uint32_t> targets;         // semantic ids of the accepted instances
  std::set<std::uint32_t> seen_now;        // seen in this subtask (eval-side rendering)
  std::set<std::uint32_t> seen_before;     // seen in earlier subtasks of the episode
  std::set<std::uint32_t> reached_before;  // targets of earlier successful subtasks
  // ground-truth identity of the node of each object decision, in order
  // (nullopt: the node matched no instance)
  std::vector<std::optional<std::uint32_t>> decided_instances;
  std::optional<std::uint32_t> final_instance;  // of the last object decision when it stopped
  std::map<std::uint32_t, std::string> category_of;  // semantic id -> category
  std::string target_category;
  double stop_distance_m = 0.0;            // geodesic to the nearest view point at the end
};

struct FailureCause {
  results::ErrorCategory category = results::ErrorCategory::none;
  std::string reason;  // one line
};

FailureCause classify_failure(const FailureEvidence& evidence);

// The semantic instance a node box most likely is: an instance whose box
// (grown by 0.3 m) holds the node's centre, the nearest such centre first;
// else the nearest instance centre within 1 m; nullopt otherwise.
std::optional<std::uint32_t> identify_instance(const Box3f& node_box,
                                               const std::map<std::uint32_t, Box3f>& instance_boxes);

}  // namespace stegnav::eval
