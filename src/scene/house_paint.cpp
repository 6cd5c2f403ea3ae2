#include "house_paint.hpp"

namespace stegnav::scene {
namespace {

struct Swatch {
  const char* name;
  float r, g, b;
};

const Swatch kWood[] = {
    {"oak", 0.62f, 0.45f, 0.28f},   {"walnut", 0.40f, 0.27f, 0.17f}, {"maple", 0.78f, 0.62f, 0.42f},
    {"ash", 0.70f, 0.60f, 0.48f},   {"cherry", 0.55f, 0.30f, 0.20f}, {"grey oak", 0.58f, 0.54f, 0.48f},
};
const Swatch kTile[] = {
    {"light grey tile", 0.80f, 0.80f, 0.78f}, {"beige tile", 0.82f, 0.76f, 0.64f},
    {"slate tile", 0.38f, 0.40f, 0.42f},      {"terracotta tile", 0.70f, 0.40f, 0.28f},
    {"white tile", 0.90f, 0.90f, 0.88f},
};
const Swatch kWall[] = {
    {"white", 0.92f, 0.92f, 0.90f},      {"cream", 0.93f, 0.89f, 0.78f}, {"pale blue", 0.75f, 0.83f, 0.90f},
    {"sage", 0.73f, 0.80f, 0.70f},       {"light grey", 0.82f, 0.82f, 0.82f}, {"peach", 0.95f, 0.82f, 0.72f},
    {"lavender", 0.82f, 0.78f, 0.90f},   {"sand", 0.86f, 0.80f, 0.66f},
};
// the light tones of kWall, for wet rooms
const Swatch kLightWall[] = {
    {"white", 0.92f, 0.92f, 0.90f}, {"pale blue", 0.75f, 0.83f, 0.90f}, {"light grey", 0.82f, 0.82f, 0.82f},
};

// splitmix64: a well-mixed hash of (seed, region, salt), so that paints do not
// depend on any random generator's state
std::uint64_t mix(std::uint64_t seed, int region_id, std::uint64_t salt) {
  std::uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(region_id) * 0xBF58476D1CE4E5B9ull + salt;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

template <size_t N>
Paint pick(const Swatch (&swatches)[N], const char* prefix, std::uint64_t hash) {
  const Swatch& s = swatches[hash % N];
  return Paint{std::string(prefix) + s.name, Vec3f(s.r, s.g, s.b)};
}

bool wet(RoomType type) {
  return type == RoomType::kitchen || type == RoomType::bathroom || type == RoomType::laundry_room;
}

}  // namespace

Paint floor_paint(RoomType type, std::uint64_t seed, int region_id) {
  const std::uint64_t hash = mix(seed, region_id, 1);
  return wet(type) ? pick(kTile, "floor ", hash) : pick(kWood, "floor ", hash);
}

Paint wall_paint(RoomType type, std::uint64_t seed, int region_id) {
  const std::uint64_t hash = mix(seed, region_id, 2);
  return type == RoomType::bathroom || type == RoomType::kitchen ? pick(kLightWall, "wall ", hash)
                                                                 : pick(kWall, "wall ", hash);
}

Paint ceiling_paint() { return Paint{"ceiling white", Vec3f(0.95f, 0.95f, 0.94f)}; }

}  // namespace stegnav::scene
