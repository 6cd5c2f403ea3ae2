#include "offline_graph.hpp"

#include <algorithm>
#include <cctype>

#include "offline_text.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm::offline {
namespace {

// "yes" / "no" -> bool
std::optional<bool> yes_no(const std::string& text) {
  const std::string low = detail::lower(detail::trim(text));
  if (low.rfind("yes", 0) == 0) return true;
  if (low.rfind("no", 0) == 0) return false;
  return std::nullopt;
}

std::string unquote(std::string text) {
  text = detail::trim(text);
  if (text.size() >= 2 && text.front() == '"' && text.back() == '"') text = text.substr(1, text.size() - 2);
  return text;
}

// "<Word> <id>: rest" -> id and rest
std::optional<int> labelled_id(const std::string& line, const std::string& word, std::string* rest) {
  const auto tail = after(line, word + " ");
  if (!tail || tail->empty() || std::isdigit(static_cast<unsigned char>(tail->front())) == 0) return std::nullopt;
  std::string remainder;
  const auto id = leading_id(*tail, &remainder);
  const size_t colon = tail->find(':');
  if (!id || colon == std::string::npos || detail::trim(tail->substr(0, colon)) != std::to_string(*id)) {
    return std::nullopt;
  }
  *rest = remainder;
  return id;
}

std::optional<int> int_of(const std::string& text) {
  std::string rest;
  return leading_id(detail::trim(text), &rest);
}

}  // namespace

std::optional<SceneNode> read_scene_node(const std::string& line) {
  std::string rest;
  const auto id = leading_id(line, &rest);
  if (!id || line.find(':') == std::string::npos) return std::nullopt;
  const std::vector<std::string> fields = split_fields(rest);
  if (fields.size() < 2) return std::nullopt;
  SceneNode node;
  node.id = *id;
  node.category = normal_category(fields[0]);
  node.room = normal_room(fields[1]);
  if (fields.size() >= 3) {
    for (const auto& item : id_list(fields[2])) node.neighbours.push_back(item.first);
  }
  return node;
}

std::optional<Candidate> read_candidate(const std::string& line) {
  std::string rest;
  const auto id = labelled_id(line, "Instance", &rest);
  if (!id) return std::nullopt;
  Candidate candidate;
  candidate.id = *id;
  const std::vector<std::string> fields = split_fields(rest);
  candidate.category = normal_category(fields[0]);
  bool in_near = false;
  for (size_t i = 1; i < fields.size(); ++i) {
    const std::string& field = fields[i];
    if (const auto room = after(field, "room ")) {
      candidate.room = normal_room(*room);
      in_near = false;
    } else if (const auto near = after(field, "near ")) {
      in_near = true;
      for (const auto& item : id_list(*near)) candidate.near.push_back(item);
    } else if (in_near) {
      for (const auto& item : id_list(field)) candidate.near.push_back(item);
    }
  }
  return candidate;
}

const Evidence* EventGraph::evidence_at(int index) const {
  for (const Evidence& e : evidence) {
    if (e.index == index) return &e;
  }
  return nullptr;
}

namespace {

GraphObject read_object(int id, const std::string& rest) {
  GraphObject object;
  object.id = id;
  const std::vector<std::string> fields = split_fields(rest);
  object.category = normal_category(fields[0]);
  for (size_t i = 1; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (const auto v = after(f, "room ")) object.room = normal_room(*v);
    else if (const auto v = after(f, "relevance ")) object.relevance = first_number(*v);
    else if (const auto v = after(f, "description ")) object.description = unquote(*v);
    else if (const auto v = after(f, "reachable ")) object.reachable = yes_no(*v);
    else if (const auto v = after(f, "path cost ")) object.path_cost_m = first_number(*v);
    else if (const auto v = after(f, "image ")) object.image = int_of(*v);
  }
  return object;
}

GraphFrontier read_frontier(int id, const std::string& rest) {
  GraphFrontier frontier;
  frontier.id = id;
  for (const std::string& f : split_fields(rest)) {
    if (const auto v = after(f, "reachable ")) frontier.reachable = yes_no(*v);
    else if (const auto v = after(f, "path cost ")) frontier.path_cost_m = first_number(*v);
    else if (const auto v = after(f, "gain ")) frontier.gain_m2 = first_number(*v);
    else if (const auto v = after(f, "visited ")) frontier.visited = yes_no(*v).value_or(false);
    else if (const auto v = after(f, "anchors ")) frontier.anchors = id_list(*v);
    else if (const auto v = after(f, "image ")) frontier.image = int_of(*v);
  }
  return frontier;
}

std::optional<GraphRelation> read_relation(const std::string& line) {
  const size_t dash = line.find(" -- ");
  if (dash == std::string::npos) return std::nullopt;
  const std::vector<std::string> right = split_fields(line.substr(dash + 4));
  const auto a = id_list(line.substr(0, dash));
  const auto b = id_list(right[0]);
  if (a.size() != 1 || b.size() != 1) return std::nullopt;
  GraphRelation relation;
  relation.a = a[0];
  relation.b = b[0];
  if (right.size() >= 2) relation.distance_m = first_number(right[1]).value_or(0.0);
  return relation;
}

GraphEvent read_event(const std::string& rest) {
  GraphEvent event;
  const std::vector<std::string> fields = split_fields(rest);
  std::string target_id;
  event.target = detail::lower(detail::first_word(fields[0], &target_id));
  event.target_id = int_of(target_id).value_or(-1);
  for (const std::string& f : fields) {
    if (const auto v = after(f, "outcome ")) event.outcome = detail::lower(*v);
  }
  return event;
}

GraphAnchor read_anchor(const std::string& rest) {
  GraphAnchor anchor;
  const std::vector<std::string> fields = split_fields(rest);
  anchor.category = normal_category(fields[0]);
  for (size_t i = 1; i < fields.size(); ++i) {
    const std::string& f = fields[i];
    if (const auto v = after(f, "modality ")) anchor.modality = detail::lower(*v);
    else if (const auto v = after(f, "query ")) anchor.query = unquote(*v);
    else if (const auto v = after(f, "room ")) anchor.room = normal_room(*v);
    else if (const auto v = after(f, "node ")) anchor.node = int_of(*v);
  }
  return anchor;
}

}  // namespace

EventGraph read_event_graph(const PromptText& prompt) {
  EventGraph graph;
  for (size_t i = 0; i < prompt.lines.size(); ++i) {
    const std::string& line = prompt.lines[i];
    std::string rest;
    if (const auto query = after(line, "Query Event:")) {
      for (const std::string& f : split_fields(*query)) {
        if (const auto v = after(f, "target ")) graph.target = normal_category(*v);
        else if (const auto v = after(f, "modality ")) graph.modality = detail::lower(*v);
      }
    } else if (const auto id = labelled_id(line, "Object", &rest)) {
      graph.objects.push_back(read_object(*id, rest));
    } else if (const auto id = labelled_id(line, "Frontier", &rest)) {
      graph.frontiers.push_back(read_frontier(*id, rest));
    } else if (labelled_id(line, "Event", &rest)) {
      graph.events.push_back(read_event(rest));
    } else if (labelled_id(line, "Anchor", &rest)) {
      graph.anchors.push_back(read_anchor(rest));
    } else if (const auto id = labelled_id(line, "Image", &rest)) {
      // the Visual Evidence line and the image list's line: keep one entry, with the image
      const RgbImage* image = prompt.image_after(i);
      auto known = std::find_if(graph.evidence.begin(), graph.evidence.end(),
                                [&](const Evidence& e) { return e.index == *id; });
      if (known == graph.evidence.end()) {
        graph.evidence.push_back({*id, detail::lower(rest), image});
      } else if (known->image == nullptr) {
        known->image = image;
      }
    } else if (const auto relation = read_relation(line)) {
      graph.relations.push_back(*relation);
    }
  }
  return graph;
}

std::optional<Observation> read_observation(const std::string& line) {
  const auto tail = after(line, "Observation ");
  if (!tail) return std::nullopt;
  std::string rest;
  const auto index = leading_id(*tail, &rest);
  const size_t colon = tail->find("):");
  if (!index || colon == std::string::npos) return std::nullopt;
  Observation observation;
  observation.index = *index;
  std::string caption = detail::trim(tail->substr(colon + 2));
  const size_t sees = caption.find("sees ");
  if (sees != std::string::npos) caption = caption.substr(sees + 5);
  for (const std::string& item : split_fields(caption)) {
    // "<category> <confidence> at <depth> m"
    std::string words = item;
    const size_t at = words.find(" at ");
    SeenLabel label;
    if (at != std::string::npos) {
      label.distance_m = first_number(words.substr(at + 4));
      words = words.substr(0, at);
    }
    const size_t space = words.rfind(' ');
    if (space == std::string::npos) continue;
    const auto confidence = detail::parse_number(words.substr(space + 1));
    if (!confidence) continue;
    label.category = normal_category(words.substr(0, space));
    label.confidence = *confidence;
    observation.labels.push_back(label);
  }
  return observation;
}

}  // namespace stegnav::vlm::offline
