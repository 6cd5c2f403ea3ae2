// Built-in tables: dining tables, coffee tables, desks.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

constexpr float kTopT = 0.04f;  // table top thickness (in metres)

// shape 0: a rectangular top on four square legs; 1: a round top on a
// pedestal (width = depth); 2: a rectangular top on round metal legs.
void build_table(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const int shape = b->variant().shape;
  if (shape == 1) {
    b->cylinder("top", b->main(), {0.0f, h - kTopT, 0.0f}, hx, kTopT);
    b->cylinder("column", b->trim(), {0.0f, 0.03f, 0.0f}, 0.05f, h - kTopT - 0.03f);
    b->cylinder("base", b->trim(), {0.0f, 0.0f, 0.0f}, 0.5f * hx, 0.03f);
    return;
  }
  b->box("top", b->main(), {-hx, h - kTopT, -hz}, {hx, h, hz});
  b->corner_legs("leg", b->trim(), hx - 0.04f, hz - 0.04f, shape == 2 ? 0.035f : 0.06f, h - kTopT,
                 shape == 2);
  // an apron under the top of the wooden one
  if (shape == 0) {
    b->box("apron", b->trim(), {-hx + 0.05f, h - kTopT - 0.08f, -hz + 0.05f},
           {hx - 0.05f, h - kTopT, hz - 0.05f});
  }
}

// shape 0: a rectangular top with a lower shelf on four legs; 1: a round
// top on four round legs.
void build_coffee_table(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->cylinder("top", b->main(), {0.0f, h - kTopT, 0.0f}, hx, kTopT);
    b->corner_legs("leg", b->trim(), 0.6f * hx, 0.6f * hz, 0.04f, h - kTopT, true);
    return;
  }
  b->box("top", b->main(), {-hx, h - kTopT, -hz}, {hx, h, hz});
  b->box("shelf", b->main(), {-hx + 0.05f, 0.1f, -hz + 0.05f}, {hx - 0.05f, 0.12f, hz - 0.05f});
  b->corner_legs("leg", b->trim(), hx - 0.02f, hz - 0.02f, 0.05f, h - kTopT, false);
}

// shape 0: a top on a drawer pedestal (right) and two legs (left); 1: a top
// on four metal legs with a modesty panel at the back.
void build_desk(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("top", b->main(), {-hx, h - kTopT, -hz}, {hx, h, hz});
  if (b->variant().shape == 1) {
    b->corner_legs("leg", b->trim(), hx - 0.02f, hz - 0.02f, 0.04f, h - kTopT, false);
    b->box("panel", b->main(), {-hx + 0.06f, 0.3f, -hz + 0.03f}, {hx - 0.06f, h - kTopT, -hz + 0.05f});
    return;
  }
  const float pedestal = 0.4f;
  b->box("pedestal", b->main(), {hx - pedestal, 0.0f, -hz + 0.02f}, {hx - 0.01f, h - kTopT, hz - 0.04f});
  for (int k = 0; k < 3; ++k) {
    const float y0 = 0.02f + k * (h - kTopT - 0.02f) / 3.0f;
    const float y1 = y0 + (h - kTopT - 0.02f) / 3.0f - 0.01f;
    b->box("drawer", b->main(), {hx - pedestal + 0.01f, y0, hz - 0.04f}, {hx - 0.02f, y1, hz - 0.025f});
    b->box("handle", b->trim(), {hx - 0.26f, y1 - 0.05f, hz - 0.025f},
           {hx - 0.15f, y1 - 0.035f, hz - 0.005f});
  }
  for (float sz : {-1.0f, 1.0f}) {
    const float z0 = sz > 0 ? hz - 0.1f : -hz + 0.04f;
    b->box("leg", b->trim(), {-hx + 0.02f, 0.0f, z0}, {-hx + 0.08f, h - kTopT, z0 + 0.06f});
  }
}

}  // namespace

std::vector<PrimitiveKind> table_kinds() {
  return {
      {"table", "Living room", build_table,
       {{"wood_brown", "Dining table", 0, {1.6f, 0.75f, 0.9f}, "brown", kWood, kDarkWood},
        {"round_white", "Round table", 1, {1.0f, 0.74f, 1.0f}, "white", kWhite, kSteel},
        {"glass_black", "Black table", 2, {1.4f, 0.76f, 0.8f}, "black", kBlack, kSteel}}},
      {"coffee table", "Living room", build_coffee_table,
       {{"wood_brown", "Coffee table", 0, {1.1f, 0.45f, 0.6f}, "brown", kLightWood, kWood},
        {"round_black", "Round coffee table", 1, {0.8f, 0.42f, 0.8f}, "black", kBlack, kSteel}}},
      {"desk", "Office", build_desk,
       {{"wood_brown", "Desk", 0, {1.2f, 0.75f, 0.6f}, "brown", kWood, kSteel},
        {"white", "White desk", 1, {1.4f, 0.74f, 0.7f}, "white", kWhite, kGrey}}},
  };
}

}  // namespace stegnav::scene
