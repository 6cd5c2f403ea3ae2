#pragma once
// The offline reasoner's five rule sets (private to src/vlm), one file each:
// offline_prefilter.cpp, offline_grounding.cpp, offline_navigation.cpp,
// offline_verification.cpp, offline_identity.cpp. Each reads a recognised
// prompt and returns the reply text in its prompt's output format.
#include <cmath>
#include <cstdint>
#include <set>
#include <string>
#include <string_view>

#include "stegnav/core/room_priors.hpp"
#include "stegnav/vlm/offline_priors.hpp"
#include "stegnav/vlm/offline_reasoner.hpp"
#include "offline_prompt.hpp"
#include "offline_text.hpp"

namespace stegnav::vlm::offline {

// The logistic function, 1 / (1 + e^-x): a score's weight in (0, 1).
inline double sigmoid(double x) { return 1.0 / (1.0 + std::exp(-x)); }

// Seeded, stateless noise: a hash of the seed, the request's text and an
// item key, mapped to [-1, 1]. The same seed and request give the same draws.
class Noise {
 public:
  Noise(std::uint64_t seed, std::string_view request_text);
  // A draw in [-1, 1] for `key` (e.g. "node 12").
  double draw(std::string_view key) const;

 private:
  std::uint64_t base_ = 0;
};

struct Context {
  const OfflineReasonerConfig& config;
  const ReasonerPriors& priors;
  const RoomPriors& rooms;
  Noise noise;

  // Every category the priors know (for reading questions).
  std::set<std::string> categories() const;
  // How much `category` stands for `target`: 1 exact, `look_alike` for a
  // look-alike, else 0.
  double match(const std::string& target, const std::string& category, double look_alike) const;
  // Room prior of `category` in `room` (normal_room spelling; 0 when unknown).
  double room_weight(const std::string& room, const std::string& category) const;
  // config.noise * draw(key)
  double jitter(std::string_view key) const { return config.noise * noise.draw(key); }
};

// The question of a "Question: ..." line (the first one), "" when absent.
std::string question_line(const PromptText& prompt);

std::string answer_prefilter(const PromptText& prompt, const Context& context);
std::string answer_grounding(const PromptText& prompt, const Context& context);
std::string answer_navigation(const PromptText& prompt, const Context& context);
std::string answer_verification(const PromptText& prompt, const Context& context);
std::string answer_identity(const PromptText& prompt, const Context& context);

// Description facts scored against what is known of an instance: its
// category, room, neighbour categories and view; used by grounding and by
// navigation without grounding. `evidence` gets a few words per fact.
struct InstanceEvidence {
  std::string category;
  std::string room;                   // normal_room
  std::vector<std::string> near;      // neighbour categories
  const RgbImage* view = nullptr;
};
double description_match(const DescriptionFacts& facts, const std::string& target, const InstanceEvidence& instance,
                         const Context& context, std::string* evidence);

}  // namespace stegnav::vlm::offline
