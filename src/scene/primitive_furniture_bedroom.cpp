// Built-in bedroom furniture: beds, nightstands, dressers, wardrobes, mirrors.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// Legs and side rails holding thick bedding of the main colour, and a
// headboard at the back (-z). shape 1 adds a footboard.
void build_bed(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float head_t = 0.06f;
  const bool footboard = b->variant().shape == 1;
  const float foot_t = footboard ? 0.05f : 0.0f;
  b->box("headboard", b->trim(), {-hx, 0.0f, -hz}, {hx, h, -hz + head_t});
  if (footboard) b->box("footboard", b->trim(), {-hx, 0.0f, hz - foot_t}, {hx, 0.55f * h, hz});
  const float z0 = -hz + head_t, z1 = hz - foot_t;
  b->corner_legs("leg", b->trim(), hx, hz, 0.06f, 0.12f, false);
  b->box("rail", b->trim(), {-hx, 0.12f, z0}, {-hx + 0.04f, 0.3f, z1});
  b->box("rail", b->trim(), {hx - 0.04f, 0.12f, z0}, {hx, 0.3f, z1});
  if (!footboard) b->box("rail", b->trim(), {-hx + 0.04f, 0.12f, z1 - 0.04f}, {hx - 0.04f, 0.3f, z1});
  b->box("bedding", b->main(), {-hx + 0.02f, 0.25f, z0}, {hx - 0.02f, 0.55f, z1 - 0.02f});
  // its pillows are objects of their own (furnish_rules.cpp), lying on the bedding at 0.55 m
}

// Case pieces: the shape chooses the fronts.
void build_nightstand(PartBuilder* b) {
  CaseStyle style;
  style.rows = b->variant().shape == 1 ? 2 : 1;
  style.leg_height_m = b->variant().shape == 1 ? 0.0f : 0.12f;
  style.round_knobs = true;
  build_case(style, b);
}

void build_dresser(PartBuilder* b) {
  CaseStyle style;
  style.rows = b->variant().shape == 1 ? 4 : 3;
  style.columns = b->variant().shape == 1 ? 1 : 2;
  style.leg_height_m = b->variant().shape == 1 ? 0.0f : 0.1f;
  build_case(style, b);
}

void build_wardrobe(PartBuilder* b) {
  CaseStyle style;
  style.columns = b->variant().shape == 1 ? 3 : 2;
  build_case(style, b);
}

// A glass panel in a frame of four bars. shape 0: on the wall; 1: standing
// on two feet.
void build_mirror(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const bool standing = b->variant().shape == 1;
  const float bottom = standing ? 0.05f : 0.0f;
  const float z0 = standing ? -0.02f : -hz;
  const float z1 = standing ? 0.02f : hz;
  const float f = 0.04f;
  if (standing) {
    for (float sx : {-1.0f, 1.0f}) {
      const float x0 = sx > 0 ? hx - 0.06f : -hx;
      b->box("foot", b->trim(), {x0, 0.0f, -hz}, {x0 + 0.06f, bottom, hz});
    }
  }
  b->box("frame", b->trim(), {-hx, bottom, z0}, {hx, bottom + f, z1});
  b->box("frame", b->trim(), {-hx, h - f, z0}, {hx, h, z1});
  b->box("frame", b->trim(), {-hx, bottom + f, z0}, {-hx + f, h - f, z1});
  b->box("frame", b->trim(), {hx - f, bottom + f, z0}, {hx, h - f, z1});
  b->box("glass", b->main(), {-hx + f, bottom + f, z0 + 0.005f}, {hx - f, h - f, z1 - 0.005f});
}

}  // namespace

std::vector<PrimitiveKind> bedroom_kinds() {
  return {
      {"bed", "Bedroom", build_bed,
       {{"double_white", "Double bed", 0, {1.6f, 1.0f, 2.1f}, "white", kWhite, kWood, 0.0f, 0.55f},
        {"single_blue", "Single bed", 1, {0.95f, 0.9f, 2.05f}, "blue", kBlue, kLightWood, 0.0f, 0.55f},
        {"double_red", "Double bed with red duvet", 1, {1.5f, 1.1f, 2.08f}, "red", kRed, kDarkWood, 0.0f, 0.55f}}},
      {"nightstand", "Bedroom", build_nightstand,
       {{"wood_brown", "Bedside table", 0, {0.45f, 0.55f, 0.4f}, "brown", kWood, kDarkWood},
        {"white", "White bedside table", 1, {0.5f, 0.5f, 0.4f}, "white", kWhite, kSteel}}},
      {"dresser", "Bedroom", build_dresser,
       {{"wood_brown", "Chest of drawers", 0, {1.2f, 0.8f, 0.5f}, "brown", kWood, kBlack},
        {"white", "White dresser", 1, {0.8f, 1.0f, 0.45f}, "white", kWhite, kSteel}}},
      {"wardrobe", "Bedroom", build_wardrobe,
       {{"wood_brown", "Wardrobe", 0, {1.2f, 2.0f, 0.6f}, "brown", kWood, kSteel},
        {"white", "White wardrobe", 1, {1.5f, 2.1f, 0.6f}, "white", kWhite, kGrey}}},
      {"mirror", "Bedroom", build_mirror,
       {{"wall_gold", "Wall mirror", 0, {0.6f, 0.9f, 0.03f}, "grey", kGlass, kYellow, 1.0f},
        {"standing_black", "Standing mirror", 1, {0.5f, 1.6f, 0.35f}, "grey", kGlass, kBlack}}},
  };
}

}  // namespace stegnav::scene
