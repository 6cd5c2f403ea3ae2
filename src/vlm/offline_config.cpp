// The offline reasoner's config: each weights struct lists its fields once
// (visit_fields), for reading, validating and the identity's JSON.
#include "stegnav/vlm/offline_reasoner.hpp"

#include <nlohmann/json.hpp>

#include "stegnav/core/config_fields.hpp"

namespace stegnav::vlm {
namespace {

enum class Range { non_negative, positive, unit };

bool in_range(double v, Range range) {
  switch (range) {
    case Range::non_negative: return v >= 0.0;
    case Range::positive: return v > 0.0;
    case Range::unit: return v >= 0.0 && v <= 1.0;
  }
  return false;
}

const char* requirement(Range range) {
  switch (range) {
    case Range::non_negative: return ">= 0";
    case Range::positive: return "> 0";
    case Range::unit: return "in [0, 1]";
  }
  return "";
}

template <typename W, typename F>
void visit_fields(W& w, F f) {
  if constexpr (std::is_same_v<std::decay_t<W>, OfflinePrefilterWeights>) {
    f("look_alike", w.look_alike, Range::unit);
    f("co_occurrence", w.co_occurrence, Range::non_negative);
    f("room", w.room, Range::non_negative);
    f("neighbour", w.neighbour, Range::non_negative);
    f("diversity", w.diversity, Range::non_negative);
    f("min_score", w.min_score, Range::non_negative);
  } else if constexpr (std::is_same_v<std::decay_t<W>, OfflineGroundingWeights>) {
    f("sharpness", w.sharpness, Range::positive);
    f("midpoint", w.midpoint, Range::unit);
    f("relative", w.relative, Range::non_negative);
    f("colour", w.colour, Range::non_negative);
    f("room", w.room, Range::non_negative);
    f("support", w.support, Range::non_negative);
    f("next_to", w.next_to, Range::non_negative);
    f("colour_full_share", w.colour_full_share, Range::unit);
    f("look_alike_factor", w.look_alike_factor, Range::unit);
    f("other_factor", w.other_factor, Range::unit);
  } else if constexpr (std::is_same_v<std::decay_t<W>, OfflineNavigationWeights>) {
    f("relevance_threshold", w.relevance_threshold, Range::unit);
    f("unknown_relevance", w.unknown_relevance, Range::unit);
    f("look_alike_factor", w.look_alike_factor, Range::unit);
    f("object_cost_per_m", w.object_cost_per_m, Range::non_negative);
    f("anchor_bonus", w.anchor_bonus, Range::non_negative);
    f("revisit_penalty", w.revisit_penalty, Range::non_negative);
    f("image_threshold", w.image_threshold, Range::unit);
    f("gain_half_m2", w.gain_half_m2, Range::positive);
    f("frontier_cost_per_m", w.frontier_cost_per_m, Range::non_negative);
    f("visited_penalty", w.visited_penalty, Range::non_negative);
    f("recent_penalty", w.recent_penalty, Range::non_negative);
    f("continue_bonus", w.continue_bonus, Range::non_negative);
    f("semantic", w.semantic, Range::non_negative);
  } else if constexpr (std::is_same_v<std::decay_t<W>, OfflineVerificationWeights>) {
    f("max_distance_m", w.max_distance_m, Range::positive);
    f("min_confidence", w.min_confidence, Range::unit);
    f("image_similarity", w.image_similarity, Range::unit);
    f("colour_share", w.colour_share, Range::unit);
  } else {
    static_assert(std::is_same_v<std::decay_t<W>, OfflineIdentityWeights>);
    f("image_similarity", w.image_similarity, Range::unit);
    f("colour_share", w.colour_share, Range::unit);
  }
}

template <typename W>
void check_weights(const std::string& where, const W& weights) {
  visit_fields(weights, [&](const char* key, const double& value, Range range) {
    if (!in_range(value, range)) throw Error(cat(where, ".", key, " = ", value, ": must be ", requirement(range)));
  });
}

// One weights struct as a nested object of the field list.
template <typename Archive, typename W>
void weights_group(Archive* a, const char* key, W* weights) {
  a->group(key, [weights](auto* g) {
    visit_fields(*weights, [g](const char* name, double& value, Range range) {
      g->field(name, &value, [range](double v) { return in_range(v, range); }, requirement(range));
    });
  });
}

// The field list of the "offline" section.
template <typename Archive>
void offline_fields(Archive* a, OfflineReasonerConfig* c) {
  a->field_as(
      "seed", &c->seed, [](std::uint64_t v) { return static_cast<std::int64_t>(v); },
      [](std::int64_t v) { return static_cast<std::uint64_t>(v); }, [](std::int64_t v) { return v >= 0; }, ">= 0");
  const auto non_empty = [](const std::string& v) { return !v.empty(); };
  a->field("priors_path", &c->priors_path, non_empty, "non-empty");
  a->field("room_priors_path", &c->room_priors_path, non_empty, "non-empty");
  a->field("noise", &c->noise, [](double v) { return v >= 0.0; }, ">= 0");
  a->field("centre_fraction", &c->centre_fraction, [](double v) { return v > 0.0 && v <= 1.0; }, "in (0, 1]");
  weights_group(a, "prefilter", &c->prefilter);
  weights_group(a, "grounding", &c->grounding);
  weights_group(a, "navigation", &c->navigation);
  weights_group(a, "verification", &c->verification);
  weights_group(a, "identity", &c->identity);
}

}  // namespace

void OfflineReasonerConfig::validate(const std::string& where) const {
  if (priors_path.empty()) throw Error(cat(where, ": offline.priors_path: must not be empty"));
  if (room_priors_path.empty()) throw Error(cat(where, ": offline.room_priors_path: must not be empty"));
  if (!(noise >= 0.0)) throw Error(cat(where, ": offline.noise = ", noise, ": must be >= 0"));
  if (!(centre_fraction > 0.0 && centre_fraction <= 1.0)) {
    throw Error(cat(where, ": offline.centre_fraction = ", centre_fraction, ": must be in (0, 1]"));
  }
  check_weights(cat(where, ": offline.prefilter"), prefilter);
  check_weights(cat(where, ": offline.grounding"), grounding);
  check_weights(cat(where, ": offline.navigation"), navigation);
  check_weights(cat(where, ": offline.verification"), verification);
  check_weights(cat(where, ": offline.identity"), identity);
}

void OfflineReasonerConfig::serialize(ConfigReader* a) { offline_fields(a, this); }
void OfflineReasonerConfig::serialize(ConfigWriter* a) { offline_fields(a, this); }

nlohmann::json OfflineReasonerConfig::to_json() const { return config_to_json(*this); }

OfflineReasonerConfig read_offline_reasoner_config(JsonFields fields) {
  OfflineReasonerConfig config;
  read_config_fields(&fields, &config);
  return config;
}

}  // namespace stegnav::vlm
