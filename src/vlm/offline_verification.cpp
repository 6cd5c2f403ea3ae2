// Prompt 4, stop verification: Yes when a terminal observation's caption
// lists the target close enough (and, for instance queries, its view agrees
// with the reference image or the description's colour, and the
// observations show a neighbour the description names).
#include <algorithm>

#include "offline_graph.hpp"
#include "offline_image.hpp"
#include "offline_rules.hpp"

namespace stegnav::vlm::offline {

std::string answer_verification(const PromptText& prompt, const Context& context) {
  const OfflineVerificationWeights& w = context.config.verification;
  const RgbImage* reference = nullptr;
  std::string question;
  std::vector<Observation> observations;
  for (size_t i = 0; i < prompt.lines.size(); ++i) {
    if (const auto q = after(prompt.lines[i], "Question:")) {
      question = *q;
      reference = prompt.image_after(i);
    } else if (auto o = read_observation(prompt.lines[i])) {
      o->image = prompt.image_after(i);
      observations.push_back(std::move(*o));
    }
  }
  std::set<std::string> categories = context.categories();
  for (const Observation& o : observations) {
    for (const SeenLabel& l : o.labels) categories.insert(l.category);
  }
  const QuestionFacts query = read_question(question, categories);
  const DescriptionFacts facts = read_description(query.description, context.priors.colour_names(), query.category);
  std::optional<Feature> reference_feature;
  if (query.modality == Modality::image && reference != nullptr) reference_feature = appearance(*reference);

  // a description that names the target's neighbours (next to, on): the
  // terminal observations must show one of them too, of those a detector
  // could name at all (a description names many things no vocabulary has:
  // "a teddy bear", "sailboats")
  std::vector<std::string> context_named;
  std::vector<std::string> named_in_description = facts.next_to;
  if (!facts.support.empty()) named_in_description.push_back(facts.support);
  for (const std::string& named : named_in_description) {
    const bool nameable = std::any_of(categories.begin(), categories.end(),
                                      [&](const std::string& c) { return same_thing(c, named); });
    if (nameable) context_named.push_back(named);
  }
  bool context_seen = context_named.empty() || query.modality != Modality::description;
  for (const Observation& o : observations) {
    for (const SeenLabel& l : o.labels) {
      for (const std::string& named : context_named) context_seen |= same_thing(l.category, named);
    }
  }

  std::string why_not = cat("no ", query.category, " within ", fixed2(w.max_distance_m), " m");
  for (const Observation& o : observations) {
    for (const SeenLabel& label : o.labels) {
      if (label.category != query.category || label.confidence < w.min_confidence) continue;
      if (label.distance_m && *label.distance_m > w.max_distance_m) continue;
      const std::string seen = cat(query.category, " at ", label.distance_m ? fixed2(*label.distance_m) : "?",
                                   " m in observation ", o.index);
      if (reference_feature && o.image != nullptr) {
        const double sim = similarity(*reference_feature, appearance(*o.image));
        if (sim + context.jitter(cat("observation ", o.index)) < w.image_similarity) {
          why_not = cat(seen, " but the view is unlike the reference (similarity ", fixed2(sim), ")");
          continue;
        }
        return cat("Yes\n", seen, ", matching the reference image\n");
      }
      if (!context_seen) {
        std::string named;
        for (const std::string& c : context_named) named += (named.empty() ? "" : " or ") + c;
        why_not = cat(seen, " but no ", named, " is in view around it");
        continue;
      }
      if (query.modality == Modality::description && !facts.colour.empty() && o.image != nullptr) {
        const ColourReading reading = read_colour(*o.image, context.priors, context.config.centre_fraction);
        const double share = reading.share_of(facts.colour) + context.jitter(cat("observation ", o.index));
        if (share < w.colour_share) {
          why_not = cat(seen, " but it does not look ", facts.colour);
          continue;
        }
        return cat("Yes\n", seen, ", looking ", facts.colour, "\n");
      }
      return cat("Yes\n", seen, "\n");
    }
  }
  return cat("No\n", why_not, "\n");
}

}  // namespace stegnav::vlm::offline
