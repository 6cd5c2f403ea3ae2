// Prompt 5, identity of a new goal with a reached one: compare the
// instance-specific evidence of the two queries, never the category alone.
#include "offline_image.hpp"
#include "offline_rules.hpp"
#include "reply_text.hpp"

namespace stegnav::vlm::offline {
namespace {

struct IdentityGoal {
  QuestionFacts query;
  DescriptionFacts facts;
  const RgbImage* image = nullptr;
};

}  // namespace

std::string answer_identity(const PromptText& prompt, const Context& context) {
  const OfflineIdentityWeights& w = context.config.identity;
  std::vector<IdentityGoal> goals;
  const std::set<std::string> categories = context.categories();
  for (size_t i = 0; i < prompt.lines.size(); ++i) {
    const auto text = after(prompt.lines[i], "Description:");
    if (!text) continue;
    IdentityGoal goal;
    goal.query = read_question(*text, categories);
    goal.facts = read_description(goal.query.description, context.priors.colour_names(), goal.query.category);
    goal.image = prompt.image_after(i);
    goals.push_back(goal);
  }
  if (goals.size() != 2) return "I cannot tell: the request does not give two goals.";
  const IdentityGoal& a = goals[0];
  const IdentityGoal& b = goals[1];
  const double jitter = context.jitter("identity");
  if (!a.query.category.empty() && !b.query.category.empty() && a.query.category != b.query.category) {
    return "No\nthe goals name different categories\n";
  }
  if (a.image != nullptr && b.image != nullptr) {
    const double sim = similarity(appearance(*a.image), appearance(*b.image));
    const bool same = sim + jitter >= w.image_similarity;
    return cat(same ? "Yes" : "No", "\nreference images ", same ? "match" : "differ", " (similarity ", fixed2(sim),
               ")\n");
  }
  const bool a_text = a.query.modality == Modality::description;
  const bool b_text = b.query.modality == Modality::description;
  if (a_text && b_text) {
    if (detail::lower(detail::trim(a.query.description)) == detail::lower(detail::trim(b.query.description))) {
      return "Yes\nthe two descriptions are the same\n";
    }
    if (!a.facts.empty() && a.facts == b.facts) return "Yes\nthe descriptions state the same facts\n";
    return "No\nthe descriptions state different facts\n";
  }
  // an image and a description: the description's colour against the image
  const IdentityGoal* image = a.image != nullptr ? &a : (b.image != nullptr ? &b : nullptr);
  const IdentityGoal* text = a_text ? &a : (b_text ? &b : nullptr);
  if (image != nullptr && text != nullptr && !text->facts.colour.empty()) {
    const ColourReading reading = read_colour(*image->image, context.priors, context.config.centre_fraction);
    const double share = reading.share_of(text->facts.colour) + jitter;
    if (share >= w.colour_share) return cat("Yes\nthe reference image looks ", text->facts.colour, " as described\n");
    return cat("No\nthe reference image does not look ", text->facts.colour, "\n");
  }
  return "No\nnothing but the category links the two goals\n";
}

}  // namespace stegnav::vlm::offline
