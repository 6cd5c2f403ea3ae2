#include <cmath>
#include <cstdio>
#include <sstream>

#include "stegnav/agent/event_graph.hpp"

namespace stegnav::agent {

std::string fixed2(double value) {
  if (!std::isfinite(value)) return "inf";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  std::string text = buffer;
  if (text == "-0.00") text = "0.00";
  return text;
}

std::string position_xzy(const Vec3f& p) {
  return "(" + fixed2(p.x()) + ", " + fixed2(p.z()) + ", " + fixed2(p.y()) + ")";
}

std::string position_xz(const Vec2f& p) { return "(" + fixed2(p.x()) + ", " + fixed2(p.y()) + ")"; }

namespace {

const char* yes_no(bool value) { return value ? "yes" : "no"; }

// a description in quotes, its own quotes replaced so the line stays parsable
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (char c : text) out += (c == '"' ? '\'' : (c == '\n' ? ' ' : c));
  return out + "\"";
}

void write_object(std::ostringstream& out, const ObjectRow& o) {
  out << "Object " << o.id << ": " << o.category << ", room " << o.room << ", position "
      << position_xzy(o.position_m);
  if (o.relevance) out << ", relevance " << fixed2(*o.relevance);
  if (!o.description.empty()) out << ", description " << quoted(o.description);
  if (o.navigation) {
    out << ", reachable " << yes_no(o.reachable) << ", path cost " << fixed2(o.path_cost_m) << " m";
  }
  if (o.image > 0) out << ", image " << o.image;
  out << "\n";
}

void write_frontier(std::ostringstream& out, const FrontierRow& f) {
  out << "Frontier " << f.id << ": position " << position_xz(f.position_xz);
  if (f.navigation) {
    out << ", reachable " << yes_no(f.reachable) << ", path cost " << fixed2(f.path_cost_m) << " m, gain "
        << fixed2(f.gain_m2) << " m2, visited " << yes_no(f.visited) << ", anchors [";
    for (size_t i = 0; i < f.anchors.size(); ++i) {
      out << (i ? ", " : "") << f.anchors[i].first << " " << f.anchors[i].second;
    }
    out << "]";
  }
  if (f.image > 0) out << ", image " << f.image;
  out << "\n";
}

void write_event(std::ostringstream& out, size_t index, const RecentEventRow& e) {
  out << "Event " << index << ": " << e.target << ", from " << position_xz(e.from_xz) << " to "
      << position_xz(e.to_xz) << ", travelled " << fixed2(e.travelled_m) << " m, regions [";
  for (size_t i = 0; i < e.regions.size(); ++i) out << (i ? ", " : "") << e.regions[i];
  out << "], outcome " << e.outcome << "\n";
}

void write_anchor(std::ostringstream& out, size_t index, const AnchorRow& a) {
  out << "Anchor " << index << ": " << a.category << ", modality " << a.modality << ", query "
      << quoted(a.query) << ", room " << a.room << ", node ";
  if (a.node) {
    out << *a.node;
  } else {
    out << "none";
  }
  out << "\n";
}

}  // namespace

std::string serialize(const EventGraph& g) {
  std::ostringstream out;
  out << "Query Event: target " << g.query.category << ", modality " << g.query.modality << "\n";
  out << "Agent Node: position " << position_xz(g.agent.position_xz) << ", heading "
      << std::lround(g.agent.heading_deg) << " deg, step " << g.agent.step << " of " << g.agent.budget << "\n";
  out << "Object Nodes:\n";
  if (g.objects.empty()) out << "(none)\n";
  for (const ObjectRow& o : g.objects) write_object(out, o);
  out << "Frontier Nodes:\n";
  if (g.frontiers.empty()) out << "(none)\n";
  for (const FrontierRow& f : g.frontiers) write_frontier(out, f);
  out << "Object Relations:\n";
  if (g.relations.empty()) out << "(none)\n";
  for (const RelationRow& r : g.relations) {
    out << r.a << " " << r.a_category << " -- " << r.b << " " << r.b_category << ", " << fixed2(r.distance_m)
        << " m";
    if (r.image > 0) out << ", image " << r.image;
    out << "\n";
  }
  if (g.temporal) {
    out << "Recent Events:\n";
    if (g.recent_events.empty()) out << "(none)\n";
    for (size_t i = 0; i < g.recent_events.size(); ++i) write_event(out, i + 1, g.recent_events[i]);
    out << "Historical Anchors:\n";
    if (g.anchors.empty()) out << "(none)\n";
    for (size_t i = 0; i < g.anchors.size(); ++i) write_anchor(out, i + 1, g.anchors[i]);
  }
  out << "Visual Evidence:\n";
  if (g.images.empty()) out << "(none)\n";
  for (size_t i = 0; i < g.images.size(); ++i) out << "Image " << i + 1 << ": " << g.images[i].caption << "\n";
  std::string text = out.str();
  if (!text.empty() && text.back() == '\n') text.pop_back();
  return text;
}

std::vector<PromptListItem> image_list(const EventGraph& graph) {
  std::vector<PromptListItem> items;
  for (size_t i = 0; i < graph.images.size(); ++i) {
    items.push_back(PromptListItem{"Image " + std::to_string(i + 1) + ": " + graph.images[i].caption,
                                   graph.images[i].image});
  }
  return items;
}

}  // namespace stegnav::agent
