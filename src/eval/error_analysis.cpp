#include "stegnav/eval/error_analysis.hpp"

#include <limits>

#include "stegnav/core/error.hpp"

namespace stegnav::eval {
namespace {

bool intersects(const std::set<std::uint32_t>& a, const std::set<std::uint32_t>& b) {
  for (std::uint32_t x : a) {
    if (b.count(x)) return true;
  }
  return false;
}

std::string category_of(const FailureEvidence& e, std::uint32_t id) {
  const auto it = e.category_of.find(id);
  return it == e.category_of.end() ? std::string("unknown") : it->second;
}

}  // namespace

FailureCause classify_failure(const FailureEvidence& e) {
  if (e.crashed) return {results::ErrorCategory::execution_or_stopping_failure, "the episode threw in this subtask"};
  if (e.called_stop) {
    if (e.final_instance && e.targets.count(*e.final_instance)) {
      return {results::ErrorCategory::execution_or_stopping_failure,
              cat("stopped at the right instance ", *e.final_instance, " but ", e.stop_distance_m,
                  " m from its view points")};
    }
    if (e.final_instance && category_of(e, *e.final_instance) == e.target_category) {
      if (e.instance_query) {
        return {results::ErrorCategory::same_category_instance_confusion,
                cat("stopped at instance ", *e.final_instance, " of the right category, not the queried one")};
      }
      return {results::ErrorCategory::execution_or_stopping_failure,
              cat("stopped near a ", e.target_category, " (", *e.final_instance, ") but outside the success radius")};
    }
    if (e.final_instance) {
      return {results::ErrorCategory::target_grounding_failure,
              cat("stopped at a ", category_of(e, *e.final_instance), " (", *e.final_instance, "), not a ",
                  e.target_category)};
    }
    return {results::ErrorCategory::target_grounding_failure, "stopped at something that is no target instance"};
  }
  // ran out of budget
  const bool known_before = intersects(e.targets, e.seen_before) || intersects(e.targets, e.reached_before);
  const bool seen_now = intersects(e.targets, e.seen_now);
  bool headed_for_target = false;
  bool chose_other_instance = false;
  for (const auto& decided : e.decided_instances) {
    if (!decided) continue;
    if (e.targets.count(*decided)) headed_for_target = true;
    if (!e.targets.count(*decided) && category_of(e, *decided) == e.target_category) chose_other_instance = true;
  }
  if (known_before && !headed_for_target) {
    return {results::ErrorCategory::memory_recall_failure,
            "a target instance was seen or reached earlier in the episode and not recalled"};
  }
  if (seen_now || known_before) {
    if (headed_for_target) {
      return {results::ErrorCategory::execution_or_stopping_failure, "headed for the target but never stopped there"};
    }
    if (chose_other_instance && e.instance_query) {
      return {results::ErrorCategory::same_category_instance_confusion,
              "pursued another instance of the category while the target was in view"};
    }
    return {results::ErrorCategory::target_grounding_failure, "the target was in view but never chosen"};
  }
  return {results::ErrorCategory::inefficient_exploration, "no target instance was ever seen"};
}

std::optional<std::uint32_t> identify_instance(const Box3f& node_box,
                                               const std::map<std::uint32_t, Box3f>& instance_boxes) {
  if (node_box.empty()) return std::nullopt;
  const Vec3f c = node_box.center_m();
  std::optional<std::uint32_t> inside;
  double inside_distance = std::numeric_limits<double>::infinity();
  std::optional<std::uint32_t> nearest;
  double nearest_distance = 1.0;
  for (const auto& [id, box] : instance_boxes) {
    const double d = (box.center_m() - c).norm();
    const Vec3f grow = Vec3f::Constant(0.3f);
    const bool holds = ((box.min_m - grow).array() <= c.array()).all() && (c.array() <= (box.max_m + grow).array()).all();
    if (holds && d < inside_distance) inside_distance = d, inside = id;
    if (d < nearest_distance) nearest_distance = d, nearest = id;
  }
  return inside ? inside : nearest;
}

}  // namespace stegnav::eval
