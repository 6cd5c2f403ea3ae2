// Built-in seating: chairs, armchairs, sofas, stools, benches.
#include <algorithm>

#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// shape 0: square legs and a slatted back; 1: round legs and a solid back;
// 2: an office chair on a pedestal with a cross base.
void build_chair(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const int shape = b->variant().shape;
  const float seat_top = 0.5f * h;
  if (shape == 2) {
    b->box("base", b->trim(), {-hx, 0.0f, -0.03f}, {hx, 0.06f, 0.03f});
    b->box("base", b->trim(), {-0.03f, 0.0f, -hz}, {0.03f, 0.06f, hz});
    b->cylinder("column", b->trim(), {0.0f, 0.06f, 0.0f}, 0.03f, seat_top - 0.14f);
    b->box("seat", b->main(), {-0.8f * hx, seat_top - 0.08f, -0.8f * hz}, {0.8f * hx, seat_top, 0.8f * hz});
    b->box("back", b->main(), {-0.75f * hx, seat_top + 0.04f, -hz}, {0.75f * hx, h, -hz + 0.07f});
    b->box("back_support", b->trim(), {-0.04f, seat_top - 0.08f, -hz + 0.02f},
           {0.04f, seat_top + 0.1f, -hz + 0.06f});
    return;
  }
  const float t = 0.04f;
  const float seat_t = 0.05f;
  b->corner_legs("leg", b->trim(), hx, hz, t, seat_top - seat_t, shape == 1);
  b->box("seat", b->main(), {-hx, seat_top - seat_t, -hz}, {hx, seat_top, hz});
  if (shape == 1) {
    b->box("back", b->main(), {-hx, seat_top, -hz}, {hx, h, -hz + 0.04f});
    return;
  }
  // two posts and three slats
  for (float sx : {-1.0f, 1.0f}) {
    b->box("back_post", b->main(), {sx > 0 ? hx - t : -hx, seat_top, -hz},
           {sx > 0 ? hx : -hx + t, h, -hz + t});
  }
  for (int s = 0; s < 3; ++s) {
    const float y1 = h - s * 0.1f;
    b->box("back_slat", b->main(), {-hx + t, y1 - 0.06f, -hz + 0.005f}, {hx - t, y1, -hz + t - 0.005f});
  }
}

// Upholstered seats: a base, `seats` cushions (their top 0.36 m above the
// foot: the variants' seat_height_m), arms and a back. shape 0:
// on a plinth with wide arms; 1: on round legs; 2: low, thin arms.
void build_upholstered(PartBuilder* b, int seats) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const int shape = b->variant().shape;
  const float arm = shape == 2 ? 0.08f : 0.16f;
  const float back_t = 0.2f;
  // round legs, or a recessed plinth
  const float foot = shape == 1 ? 0.12f : 0.06f;
  if (shape == 1) {
    b->corner_legs("leg", b->trim(), hx, hz, 0.05f, foot, true);
  } else {
    b->box("plinth", b->trim(), {-hx + 0.03f, 0.0f, -hz + 0.03f}, {hx - 0.03f, foot, hz - 0.03f});
  }
  const float base_top = foot + 0.22f;
  b->box("base", b->main(), {-hx, foot, -hz}, {hx, base_top, hz});
  const float inner = hx - arm;
  const float cushion_w = 2.0f * inner / seats;
  for (int s = 0; s < seats; ++s) {
    const float x0 = -inner + s * cushion_w;
    b->box("cushion", b->main(), {x0 + 0.005f, base_top, -hz + back_t},
           {x0 + cushion_w - 0.005f, base_top + 0.14f, hz - 0.01f});
  }
  const float arm_top = std::min(h - 0.05f, base_top + 0.3f);
  b->box("arm", b->main(), {-hx, base_top, -hz}, {-inner, arm_top, hz});
  b->box("arm", b->main(), {inner, base_top, -hz}, {hx, arm_top, hz});
  b->box("back", b->main(), {-inner, base_top, -hz}, {inner, h, -hz + back_t});
}

void build_armchair(PartBuilder* b) { build_upholstered(b, 1); }
void build_sofa(PartBuilder* b) { build_upholstered(b, b->variant().shape == 2 ? 2 : 3); }

// shape 0: a round seat on four legs; 1: a bar stool on a pedestal with a footrest.
void build_stool(PartBuilder* b) {
  const float hx = b->hx(), h = b->h();
  if (b->variant().shape == 0) {
    b->corner_legs("leg", b->trim(), 0.85f * hx, 0.85f * hx, 0.035f, h - 0.04f, true);
    b->cylinder("seat", b->main(), {0.0f, h - 0.04f, 0.0f}, hx, 0.04f);
    return;
  }
  const float seat_t = 0.08f;
  b->cylinder("base", b->trim(), {0.0f, 0.0f, 0.0f}, 0.6f * hx, 0.03f);
  b->cylinder("column", b->trim(), {0.0f, 0.03f, 0.0f}, 0.025f, h - seat_t - 0.03f);
  b->cylinder("footrest", b->trim(), {0.0f, 0.3f * h, 0.0f}, 0.45f * hx, 0.02f);
  b->cylinder("seat", b->main(), {0.0f, h - seat_t, 0.0f}, hx, seat_t);
}

// A plank seat on two slab legs; shape 1 adds a backrest.
void build_bench(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float seat_top = b->variant().shape == 1 ? 0.45f : h;
  for (float sx : {-1.0f, 1.0f}) {
    const float x0 = sx > 0 ? hx - 0.1f : -hx + 0.05f;
    b->box("leg", b->trim(), {x0, 0.0f, -hz}, {x0 + 0.05f, seat_top - 0.05f, hz});
  }
  b->box("seat", b->main(), {-hx, seat_top - 0.05f, -hz}, {hx, seat_top, hz});
  if (b->variant().shape == 1) b->box("back", b->main(), {-hx, seat_top + 0.1f, -hz}, {hx, h, -hz + 0.04f});
}

}  // namespace

std::vector<PrimitiveKind> seating_kinds() {
  return {
      {"chair", "Living room", build_chair,
       {{"wood_brown", "Wooden chair", 0, {0.45f, 0.9f, 0.5f}, "brown", kWood, kDarkWood},
        {"plastic_white", "Plastic chair", 1, {0.47f, 0.82f, 0.52f}, "white", kWhite, kSteel},
        {"office_black", "Office chair", 2, {0.62f, 1.0f, 0.62f}, "black", kBlack, kDarkGrey}}},
      {"armchair", "Living room", build_armchair,
       {{"fabric_blue", "Blue armchair", 0, {0.85f, 0.85f, 0.85f}, "blue", kBlue, kDarkGrey, 0.0f, 0.42f},
        {"leather_brown", "Leather armchair", 1, {0.9f, 0.95f, 0.9f}, "brown", kDarkWood, kBlack, 0.0f, 0.48f}}},
      {"sofa", "Living room", build_sofa,
       {{"fabric_grey", "Grey sofa", 0, {2.1f, 0.85f, 0.92f}, "grey", kGrey, kDarkGrey, 0.0f, 0.42f},
        {"leather_black", "Black leather sofa", 1, {1.9f, 0.8f, 0.88f}, "black", kBlack, kSteel, 0.0f, 0.48f},
        {"fabric_green", "Green two-seat sofa", 2, {1.6f, 0.75f, 0.85f}, "green", kGreen, kDarkWood, 0.0f, 0.42f}}},
      {"stool", "Kitchen", build_stool,
       {{"wood_brown", "Wooden stool", 0, {0.36f, 0.46f, 0.36f}, "brown", kLightWood, kWood},
        {"bar_red", "Red bar stool", 1, {0.4f, 0.76f, 0.4f}, "red", kRed, kSteel}}},
      {"bench", "Living room", build_bench,
       {{"wood_brown", "Wooden bench", 0, {1.2f, 0.45f, 0.38f}, "brown", kWood, kDarkWood},
        {"painted_white", "White bench with backrest", 1, {1.3f, 0.85f, 0.45f}, "white", kWhite, kGrey}}},
  };
}

}  // namespace stegnav::scene
