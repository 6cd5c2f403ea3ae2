#pragma once
// The offline reasoner: the embedded default VLM backend. It answers the
// paper's five prompts (configs/prompts/) from exactly the messages an HTTP
// model would receive: it recognises the prompt from its text, parses the
// serialised fields of docs/event_graph.md and looks at the images
// (appearance features, colour), never at VlmRequest::kind or any other side
// channel. Deterministic for a seed; its replies follow each prompt's output
// format so the parsers of output_parsers.hpp accept them. Rules and priors:
// docs/vlm.md, "Offline reasoner".
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "stegnav/core/config_fields.hpp"
#include "stegnav/core/json_fields.hpp"
#include "stegnav/core/room_priors.hpp"
#include "stegnav/vlm/backend.hpp"
#include "stegnav/vlm/image_encoding.hpp"
#include "stegnav/vlm/offline_priors.hpp"

namespace stegnav::vlm {

// Prompt 1: how a scene-graph node's score is made (exact category = 1).
struct OfflinePrefilterWeights {
  double look_alike = 0.6;     // score of a node whose category looks like the target's
  double co_occurrence = 0.5;  // times the co-occurrence prior of its category with the target's
  double room = 0.3;           // times the room prior (room_categories.json) of the target in its room
  double neighbour = 0.25;     // bonus when one of its neighbours is of the target category
  double diversity = 0.2;      // penalty per neighbour already selected (not for the target category)
  double min_score = 0.05;     // nodes scoring below are left out (the best one is always listed)
};

// Prompt 2: relevance of a candidate.
struct OfflineGroundingWeights {
  double sharpness = 12.0;       // logistic slope on the located similarity to the reference image
  double midpoint = 0.45;        // located similarity that gives relevance 0.5 to a best candidate
  double relative = 8.0;         // logit lost per unit of similarity below the best candidate's
  double colour = 0.35;          // description facts: weight of the colour
  double room = 0.25;            // ... of the room
  double support = 0.15;         // ... of "on the <category>"
  double next_to = 0.25;         // ... of "next to <category>"
  double colour_full_share = 0.35;  // share of the view's centre in the named colour that fully matches
  double look_alike_factor = 0.6;   // relevance factor of a candidate of a look-alike category
  double other_factor = 0.3;        // ... of any other category
};

// Prompt 3: choosing the next goal.
struct OfflineNavigationWeights {
  double relevance_threshold = 0.5;  // an object qualifies at or above this relevance
  double unknown_relevance = 0.5;    // relevance of a target-category object without any evidence
  double look_alike_factor = 0.5;    // relevance factor of a look-alike object
  double object_cost_per_m = 0.03;   // object score lost per metre of path cost
  double anchor_bonus = 0.3;         // bonus of the live node of a compatible historical anchor
  double revisit_penalty = 0.6;      // penalty of an object, for each recent event that ended there unverified
  double image_threshold = 0.9;      // similarity of an earlier view to the reference image for "Image <k>"
  double gain_half_m2 = 5.0;         // frontier gain term gain / (gain + gain_half_m2), in square metres
  double frontier_cost_per_m = 0.05;  // frontier score lost per metre of path cost
  double visited_penalty = 0.4;       // penalty of a frontier marked visited
  double recent_penalty = 0.5;        // penalty of a frontier a recent event reached or explored
  double continue_bonus = 0.3;        // bonus of the frontier the latest event was still heading for
  double semantic = 0.4;              // times the best link of a frontier's anchors to the target
};

// Prompt 4: stop verification.
struct OfflineVerificationWeights {
  double max_distance_m = 1.5;     // the target must be seen at most this far (median depth, metres)
  double min_confidence = 0.3;     // detector confidence needed
  double image_similarity = 0.5;   // image queries: whole view-to-reference similarity needed (docs/vlm.md)
  double colour_share = 0.15;      // description queries: share of the view's centre in the colour
};

// Prompt 5: identity of two goals.
struct OfflineIdentityWeights {
  double image_similarity = 0.9;   // two reference images at or above this are the same instance
  double colour_share = 0.3;       // an image and a description: share of its centre in the colour
};

struct OfflineReasonerConfig {
  std::uint64_t seed = 0;                                          // seeds noise and tie-breaks
  std::string priors_path = "configs/priors/reasoner.json";        // look-alikes, co-occurrence, colours
  std::string room_priors_path = "configs/priors/room_categories.json";  // category-room affinity
  double noise = 0.03;           // temperature-like: amplitude of the seeded noise added to scores, >= 0
  double centre_fraction = 0.6;  // colour reading: side of the central box, fraction of the image, (0, 1]
  OfflinePrefilterWeights prefilter;
  OfflineGroundingWeights grounding;
  OfflineNavigationWeights navigation;
  OfflineVerificationWeights verification;
  OfflineIdentityWeights identity;

  // Throws stegnav::Error naming the bad field, prefixed by `where`.
  void validate(const std::string& where) const;
  // Every field, for the backend identity (cache key).
  nlohmann::json to_json() const;
  // The field list (core/config_fields.hpp), in offline_config.cpp.
  void serialize(ConfigReader* a);
  void serialize(ConfigWriter* a);
};

// Reads the fields of `fields` (e.g. the "offline" section of the vlm config)
// over the defaults, strictly.
OfflineReasonerConfig read_offline_reasoner_config(JsonFields fields);

class OfflineReasoner : public Backend {
 public:
  static constexpr const char* kModel = "offline-reasoner-v1";
  // Estimated tokens of one image (OpenAI's count for a 512 x 512 tile).
  static constexpr long kImageTokens = 255;

  // Reads both priors files; throws stegnav::Error naming a bad file or field.
  // `encoding` is how an HTTP model would receive the images (they are
  // looked at after the same resize and codec).
  explicit OfflineReasoner(OfflineReasonerConfig config, ImageEncoding encoding = {});
  OfflineReasoner(OfflineReasonerConfig config, ReasonerPriors priors, RoomPriors room_priors,
                  ImageEncoding encoding = {});

  // Thread safe (no state changes). Metadata: backend "offline", model
  // kModel, tokens estimated (characters / 4, kImageTokens an image),
  // latency measured. An unrecognised prompt gets "I cannot answer this
  // request." (rejected by every parser), never an exception.
  VlmReply complete(const VlmRequest& request) override;
  BackendIdentity identity() const override;

  // The reply text for these messages (as sent), what complete() answers.
  std::string answer(const std::vector<Message>& messages) const;

 private:
  OfflineReasonerConfig config_;
  ReasonerPriors priors_;
  RoomPriors room_priors_;
  std::string room_priors_sha256_;
  ImageEncoding encoding_;
};

}  // namespace stegnav::vlm
