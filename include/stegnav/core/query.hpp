#pragma once
// A subtask's query as the agent sees it: GOAT-Bench's three modalities.
// The category is part of every query (the paper's q_k = (c_k, m_k)).
#include <string>
#include <string_view>

#include <vector>

#include "stegnav/core/detection.hpp"
#include "stegnav/core/image.hpp"

namespace stegnav {

enum class QueryModality { object, description, image };

std::string_view to_string(QueryModality modality);
// "object", "description" (also "language") or "image"; throws stegnav::Error otherwise.
QueryModality parse_query_modality(std::string_view name);

struct Query {
  QueryModality modality = QueryModality::object;
  std::string category;      // target category, e.g. "chair"
  std::string description;   // language query (description modality), else empty
  RgbImage reference_image;  // goal image (image modality), else empty
  // the detector's output on the goal image (what the robot's own detector
  // finds in it), most confident first; empty when none was run
  std::vector<Detection> reference_detections;

  // The <QUESTION> of the prompts (docs/event_graph.md): "Can you find the
  // chair?", "... the chair exactly described as: \"...\"?", "... the chair
  // shown in the reference image?".
  std::string question() const;
  bool instance_specific() const { return modality != QueryModality::object; }
};

}  // namespace stegnav
