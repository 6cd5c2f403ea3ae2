// What the five rule sets share: the seeded noise, category and room links.
#include <algorithm>

#include "offline_rules.hpp"

namespace stegnav::vlm::offline {
namespace {

std::uint64_t fnv1a(std::string_view text, std::uint64_t hash = 1469598103934665603ull) {
  for (const char c : text) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 1099511628211ull;
  }
  return hash;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

}  // namespace

Noise::Noise(std::uint64_t seed, std::string_view request_text)
    : base_(splitmix64(seed) ^ fnv1a(request_text)) {}

double Noise::draw(std::string_view key) const {
  const std::uint64_t bits = splitmix64(fnv1a(key, base_));
  // 53 random bits -> [0, 1) -> [-1, 1)
  return static_cast<double>(bits >> 11) / 9007199254740992.0 * 2.0 - 1.0;
}

std::set<std::string> Context::categories() const {
  std::set<std::string> names = priors.categories();
  for (const auto& [room, table] : rooms.weights) {
    for (const auto& entry : table) names.insert(entry.first);
  }
  return names;
}

double Context::match(const std::string& target, const std::string& category, double look_alike) const {
  if (category == target) return 1.0;
  return priors.look_alike(target, category) ? look_alike : 0.0;
}

double Context::room_weight(const std::string& room, const std::string& category) const {
  if (unknown_room(room)) return 0.0;
  for (const auto& [type, table] : rooms.weights) {
    if (normal_room(type) == room) return rooms.weight(type, category);
  }
  return 0.0;
}

std::string question_line(const PromptText& prompt) {
  for (const std::string& line : prompt.lines) {
    if (const auto question = after(line, "Question:")) return *question;
  }
  return "";
}

}  // namespace stegnav::vlm::offline
