// Built-in small objects for tables, shelves and counters: books, cups,
// bottles, bowls, candles, remote controls.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// shape 0: a book standing on its bottom edge, the spine at the front (+z),
// the white page edges on top; 1: a book lying flat, the page edges at the front.
void build_book(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->box("cover", b->main(), {-hx, 0.0f, -hz}, {hx, h, hz - 0.004f});
    b->box("pages", kWhite, {-hx + 0.004f, 0.004f, hz - 0.006f}, {hx - 0.004f, h - 0.004f, hz});
    return;
  }
  b->box("cover", b->main(), {-hx, 0.0f, -hz}, {hx, h - 0.004f, hz});
  b->box("pages", kWhite, {-hx + 0.003f, h - 0.006f, -hz + 0.003f}, {hx - 0.003f, h, hz - 0.006f});
}

// shape 0: a mug, its handle on the right (+x); 1: a cup on a saucer (width = depth).
void build_cup(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->cylinder("saucer", b->trim(), {0.0f, 0.0f, 0.0f}, hx, 0.012f);
    b->frustum("cup", b->main(), {0.0f, 0.012f, 0.0f}, Axis::y, 0.5f * hx, 0.7f * hx, h - 0.012f);
    return;
  }
  const float r = hz;
  b->cylinder("mug", b->main(), {-hx + r, 0.0f, 0.0f}, r, h);
  b->box("handle", b->main(), {-hx + 2.0f * r - 0.005f, 0.2f * h, -0.008f}, {hx, 0.3f * h, 0.008f});
  b->box("handle", b->main(), {-hx + 2.0f * r - 0.005f, 0.7f * h, -0.008f}, {hx, 0.8f * h, 0.008f});
  b->box("handle", b->main(), {hx - 0.01f, 0.2f * h, -0.008f}, {hx, 0.8f * h, 0.008f});
}

// A round body, a shoulder, a neck and a cap of the trim colour (width = depth).
void build_bottle(PartBuilder* b) {
  const float r = b->hx(), h = b->h();
  b->cylinder("body", b->main(), {0.0f, 0.0f, 0.0f}, r, 0.6f * h);
  b->frustum("body", b->main(), {0.0f, 0.6f * h, 0.0f}, Axis::y, r, 0.35f * r, 0.15f * h);
  b->cylinder("neck", b->main(), {0.0f, 0.75f * h, 0.0f}, 0.35f * r, 0.2f * h);
  b->cylinder("cap", b->trim(), {0.0f, 0.95f * h, 0.0f}, 0.4f * r, 0.05f * h);
}

// shape 0: an empty bowl; 1: a bowl of fruit (width = depth).
void build_bowl(PartBuilder* b) {
  const float r = b->hx(), h = b->h();
  if (b->variant().shape == 0) {
    b->frustum("bowl", b->main(), {0.0f, 0.0f, 0.0f}, Axis::y, 0.5f * r, r, h);
    return;
  }
  const float bowl_h = 0.6f * h, fruit_r = 0.4f * h;
  b->frustum("bowl", b->main(), {0.0f, 0.0f, 0.0f}, Axis::y, 0.5f * r, r, bowl_h);
  b->ellipsoid("fruit", b->trim(), {-0.3f * r, h - fruit_r, 0.0f}, Vec3f::Constant(fruit_r));
  b->ellipsoid("fruit", kOrange, {0.3f * r, h - fruit_r, 0.1f * r}, Vec3f::Constant(fruit_r));
}

// A candle with a black wick (width = depth). shape 0: a pillar; 1: a taper
// in a holder of the trim colour.
void build_candle(PartBuilder* b) {
  const float r = b->hx(), h = b->h();
  if (b->variant().shape == 1) {
    b->cylinder("holder", b->trim(), {0.0f, 0.0f, 0.0f}, r, 0.015f);
    b->cylinder("candle", b->main(), {0.0f, 0.015f, 0.0f}, 0.45f * r, h - 0.025f);
  } else {
    b->cylinder("candle", b->main(), {0.0f, 0.0f, 0.0f}, r, h - 0.01f);
  }
  b->box("wick", kBlack, {-0.002f, h - 0.01f, -0.002f}, {0.002f, h, 0.002f});
}

// A flat body with a few buttons of the trim colour near the front.
void build_remote_control(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("body", b->main(), {-hx, 0.0f, -hz}, {hx, h - 0.004f, hz});
  for (int k = 0; k < 3; ++k) {
    const float z = hz - 0.03f - 0.03f * k;
    b->box("button", b->trim(), {-0.6f * hx, h - 0.004f, z - 0.01f}, {0.6f * hx, h, z});
  }
}

}  // namespace

std::vector<PrimitiveKind> tabletop_kinds() {
  return {
      {"book", "Miscellaneous", build_book,
       {{"standing_red", "Red book", 0, {0.035f, 0.24f, 0.17f}, "red", kRed, kWhite},
        {"standing_blue", "Blue book", 0, {0.045f, 0.22f, 0.16f}, "blue", kBlue, kWhite},
        {"standing_green", "Green book", 0, {0.03f, 0.2f, 0.14f}, "green", kGreen, kWhite},
        {"standing_black", "Black book", 0, {0.05f, 0.25f, 0.18f}, "black", kBlack, kWhite},
        {"standing_yellow", "Yellow book", 0, {0.025f, 0.21f, 0.15f}, "yellow", kYellow, kWhite},
        {"lying_purple", "Book lying flat", 1, {0.17f, 0.035f, 0.24f}, "purple", kPurple, kWhite},
        {"lying_brown", "Brown book lying flat", 1, {0.15f, 0.03f, 0.21f}, "brown", kWood, kWhite}}},
      {"cup", "Kitchen", build_cup,
       {{"mug_white", "White mug", 0, {0.11f, 0.095f, 0.08f}, "white", kWhite, kWhite},
        {"mug_red", "Red mug", 0, {0.11f, 0.1f, 0.08f}, "red", kRed, kRed},
        {"saucer_blue", "Cup and saucer", 1, {0.14f, 0.075f, 0.14f}, "blue", kBlue, kBlue}}},
      {"bottle", "Kitchen", build_bottle,
       {{"wine_green", "Wine bottle", 0, {0.08f, 0.3f, 0.08f}, "green", kGreen, kBlack},
        {"water_blue", "Water bottle", 0, {0.07f, 0.25f, 0.07f}, "blue", kBlue, kWhite},
        {"soap_white", "Soap bottle", 0, {0.06f, 0.18f, 0.06f}, "white", kWhite, kPink}}},
      {"bowl", "Kitchen", build_bowl,
       {{"white", "White bowl", 0, {0.18f, 0.07f, 0.18f}, "white", kWhite, kWhite},
        {"fruit_brown", "Bowl of fruit", 1, {0.24f, 0.12f, 0.24f}, "brown", kWood, kRed},
        {"blue", "Blue bowl", 0, {0.16f, 0.06f, 0.16f}, "blue", kBlue, kBlue}}},
      {"candle", "Living room", build_candle,
       {{"pillar_white", "Candle", 0, {0.07f, 0.12f, 0.07f}, "white", kWhite, kWhite},
        {"pillar_red", "Red candle", 0, {0.06f, 0.15f, 0.06f}, "red", kRed, kRed},
        {"taper_yellow", "Candle in a holder", 1, {0.08f, 0.25f, 0.08f}, "yellow", kYellow, kYellow}}},
      {"remote control", "Living room", build_remote_control,
       {{"black", "TV remote control", 0, {0.05f, 0.02f, 0.18f}, "black", kBlack, kRed},
        {"grey", "Grey remote control", 0, {0.045f, 0.02f, 0.16f}, "grey", kGrey, kBlack}}},
  };
}

}  // namespace stegnav::scene
