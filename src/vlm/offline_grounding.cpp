// Prompt 2, instance grounding: a relevance and a few words of evidence per
// candidate, from its view (image queries) or the description's facts.
#include <algorithm>
#include <cmath>

#include "offline_graph.hpp"
#include "offline_image.hpp"
#include "offline_rules.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm::offline {
namespace {


std::string spoken(std::string category) {
  std::replace(category.begin(), category.end(), '_', ' ');
  return category;
}

void add(std::string* evidence, const std::string& words) {
  if (!evidence->empty()) *evidence += "; ";
  *evidence += words;
}

}  // namespace

double description_match(const DescriptionFacts& facts, const std::string& target, const InstanceEvidence& instance,
                         const Context& context, std::string* evidence) {
  const OfflineGroundingWeights& w = context.config.grounding;
  double sum = 0.0, weights = 0.0;
  evidence->clear();
  if (!facts.colour.empty()) {
    double m = 0.5;  // no view: cannot tell
    if (instance.view != nullptr) {
      const ColourReading reading = read_colour(*instance.view, context.priors, context.config.centre_fraction);
      m = std::min(1.0, reading.share_of(facts.colour) / std::max(w.colour_full_share, 1e-6));
      add(evidence, m >= 0.5 ? cat("looks ", facts.colour)
                             : cat("looks ", reading.dominant.empty() ? "unclear" : reading.dominant, ", not ",
                                   facts.colour));
    } else {
      add(evidence, "colour not visible");
    }
    sum += w.colour * m;
    weights += w.colour;
  }
  if (!facts.room.empty()) {
    double m = 0.5;
    if (unknown_room(instance.room)) {
      add(evidence, "room unknown");
    } else if (instance.room == facts.room) {
      m = 1.0;
      add(evidence, cat("in the ", facts.room));
    } else {
      m = 0.0;
      add(evidence, cat("in the ", instance.room, ", not the ", facts.room));
    }
    sum += w.room * m;
    weights += w.room;
  }
  std::vector<bool> used(instance.near.size(), false);
  const auto find_near = [&](const std::string& category) {
    for (size_t i = 0; i < instance.near.size(); ++i) {
      if (!used[i] && same_thing(instance.near[i], category)) {
        used[i] = true;
        return true;
      }
    }
    return false;
  };
  if (!facts.support.empty()) {
    const bool found = find_near(facts.support);
    add(evidence, found ? cat("on the ", spoken(facts.support)) : cat("no ", spoken(facts.support), " below"));
    sum += w.support * (found ? 1.0 : 0.2);
    weights += w.support;
  }
  if (!facts.next_to.empty()) {
    int found = 0;
    for (const std::string& category : facts.next_to) {
      if (find_near(category)) {
        ++found;
        add(evidence, cat("next to ", spoken(category)));
      } else {
        add(evidence, cat("no ", spoken(category), " near"));
      }
    }
    sum += w.next_to * found / static_cast<double>(facts.next_to.size());
    weights += w.next_to;
  }
  if (weights <= 0.0) {
    add(evidence, cat("a ", spoken(instance.category.empty() ? target : instance.category)));
    return 0.6;
  }
  return sum / weights;
}

std::string answer_grounding(const PromptText& prompt, const Context& context) {
  const OfflineGroundingWeights& w = context.config.grounding;
  std::string target;
  std::optional<std::string> description;
  const RgbImage* reference = nullptr;
  std::vector<Candidate> candidates;
  bool in_candidates = false;
  for (size_t i = 0; i < prompt.lines.size(); ++i) {
    const std::string& line = prompt.lines[i];
    if (const auto v = after(line, "Target category:")) target = normal_category(*v);
    else if (const auto v = after(line, "Language query:")) description = *v;
    else if (after(line, "Reference image:") && !in_candidates) reference = prompt.image_after(i);
    else if (line == "Candidates:") in_candidates = true;
    else if (in_candidates) {
      if (auto candidate = read_candidate(line)) {
        candidate->view = prompt.image_after(i);
        candidates.push_back(std::move(*candidate));
      }
    }
  }
  if (candidates.empty()) return "No candidate instance is given, so none can be scored.";

  // image query: similarity of each view to the reference, calibrated
  // against the best candidate's
  std::vector<double> sim(candidates.size(), 0.0);
  double best = 0.0;
  if (reference != nullptr && !description) {
    const ReferenceWindows ref = reference_windows(*reference);
    for (size_t i = 0; i < candidates.size(); ++i) {
      if (candidates[i].view != nullptr) sim[i] = located_similarity(ref, *candidates[i].view);
      best = std::max(best, sim[i]);
    }
  }
  const DescriptionFacts facts = description ? read_description(*description, context.priors.colour_names(), target)
                                             : DescriptionFacts{};
  std::string reply;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const Candidate& c = candidates[i];
    double relevance = 0.5;
    std::string evidence;
    if (description) {
      InstanceEvidence instance{c.category, c.room, {}, c.view};
      for (const auto& item : c.near) instance.near.push_back(item.second);
      relevance = description_match(facts, target, instance, context, &evidence);
    } else if (reference != nullptr) {
      if (c.view == nullptr) {
        relevance = 0.3;
        evidence = "no view to compare";
      } else {
        relevance = sigmoid(w.sharpness * (sim[i] - w.midpoint) - w.relative * (best - sim[i]));
        evidence = cat(sim[i] >= w.midpoint ? "view resembles" : "view unlike", " the reference (similarity ",
                       fixed2(sim[i]), ")");
      }
    } else {
      evidence = "no query evidence to compare";
    }
    if (c.category != target && !target.empty()) {
      const bool alike = context.priors.look_alike(target, c.category);
      relevance *= alike ? w.look_alike_factor : w.other_factor;
      evidence += cat("; labelled ", spoken(c.category));
    }
    relevance = std::clamp(relevance + context.jitter(cat("candidate ", c.id)), 0.0, 1.0);
    reply += cat(c.id, " ", fixed2(relevance), " ", evidence, "\n");
  }
  return reply;
}

}  // namespace stegnav::vlm::offline
