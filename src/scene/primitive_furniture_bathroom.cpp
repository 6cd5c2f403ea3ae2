// Built-in bathroom furniture: toilets, bathtubs, showers, towels.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// A cistern at the back (-z), a bowl in front on a pedestal, a seat and lid.
// shape 0: a tall cistern; 1: a low, compact one.
void build_toilet(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float tank_d = 0.18f;
  const float seat_y = 0.42f;
  const float tank_bottom = b->variant().shape == 1 ? seat_y - 0.05f : seat_y;
  b->box("cistern", b->main(), {-hx, tank_bottom, -hz}, {hx, h, -hz + tank_d});
  // the bowl spans the front: from behind the cistern to z = +hz
  const float bowl_z0 = -hz + tank_d - 0.04f;
  const float rz = 0.5f * (hz - bowl_z0);
  const Vec3f bowl_center(0.0f, seat_y - 0.12f, hz - rz);
  b->frustum("pedestal", b->main(), {0.0f, 0.0f, bowl_center.z() - 0.05f}, Axis::y, 0.12f, 0.1f,
             bowl_center.y());
  b->ellipsoid("bowl", b->main(), bowl_center, {0.9f * hx, 0.12f, rz});
  b->box("seat", b->trim(), {-0.9f * hx, seat_y - 0.02f, bowl_z0 + 0.02f}, {0.9f * hx, seat_y, hz - 0.01f});
  b->box("button", kSteel, {-0.03f, h - 0.005f, -hz + 0.06f}, {0.03f, h, -hz + 0.12f});
}

// A tub of four walls and a bottom; shape 0: built in on a plinth; 1:
// free-standing on four feet.
void build_bathtub(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float t = 0.06f;
  const float bottom = b->variant().shape == 1 ? 0.1f : 0.0f;
  if (b->variant().shape == 1) b->corner_legs("foot", b->trim(), hx - 0.05f, hz - 0.05f, 0.06f, bottom, true);
  b->box("tub", b->main(), {-hx, bottom, -hz}, {hx, bottom + 0.1f, hz});
  b->box("tub", b->main(), {-hx, bottom, -hz}, {hx, h, -hz + t});
  b->box("tub", b->main(), {-hx, bottom, hz - t}, {hx, h, hz});
  b->box("tub", b->main(), {-hx, bottom, -hz + t}, {-hx + t, h, hz - t});
  b->box("tub", b->main(), {hx - t, bottom, -hz + t}, {hx, h, hz - t});
  b->box("faucet", kSteel, {-hx + t, h - 0.12f, -0.03f}, {-hx + t + 0.12f, h - 0.08f, 0.03f});
}

// A tray, a shower column at the back and walls on the left, right and
// front (with an opening). shape 0: glass walls; 1: a curtain on a rail.
void build_shower(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float tray = 0.08f;
  b->box("tray", kWhite, {-hx, 0.0f, -hz}, {hx, tray, hz});
  b->cylinder("column", kSteel, {0.0f, tray, -hz + 0.03f}, 0.015f, h - tray - 0.03f);
  b->box("shower_head", kSteel, {-0.08f, h - 0.03f, -hz + 0.02f}, {0.08f, h, -hz + 0.2f});
  const bool curtain = b->variant().shape == 1;
  const std::string wall = curtain ? "curtain" : "glass";
  const float top = curtain ? h - 0.05f : h - 0.1f;
  const float t = curtain ? 0.01f : 0.008f;
  b->box(wall, b->main(), {-hx, tray, -hz}, {-hx + t, top, hz});
  b->box(wall, b->main(), {hx - t, tray, -hz}, {hx, top, hz});
  b->box(wall, b->main(), {-hx + t, tray, hz - t}, {curtain ? hx - t : 0.1f * hx, top, hz});
  if (curtain) b->box("rail", b->trim(), {-hx, h - 0.05f, hz - 0.02f}, {hx, h - 0.03f, hz});
}

// shape 0: a towel hanging over a rail (on the wall); 1: a stack of folded towels.
void build_towel(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 0) {
    b->box("rail", b->trim(), {-hx, h - 0.03f, -hz}, {hx, h, hz});
    b->box("towel", b->main(), {-hx + 0.05f, 0.0f, 0.0f}, {hx - 0.05f, h - 0.03f, hz});
    b->box("towel", b->main(), {-hx + 0.05f, 0.3f * h, -hz + 0.005f}, {hx - 0.05f, h - 0.03f, 0.0f});
    return;
  }
  for (int k = 0; k < 3; ++k) {
    const float inset = 0.01f * (k % 2);
    b->box("towel", b->main(), {-hx + inset, k * h / 3.0f, -hz + inset},
           {hx - inset, (k + 1) * h / 3.0f, hz - inset});
  }
}

}  // namespace

std::vector<PrimitiveKind> bathroom_kinds() {
  return {
      {"toilet", "Bathroom", build_toilet,
       {{"white", "Toilet", 0, {0.38f, 0.8f, 0.7f}, "white", kWhite, kWhite},
        {"compact_beige", "Compact toilet", 1, {0.36f, 0.7f, 0.62f}, "beige", kBeige, kBeige}}},
      {"bathtub", "Bathroom", build_bathtub,
       {{"white", "Bathtub", 0, {1.7f, 0.55f, 0.75f}, "white", kWhite, kWhite},
        {"freestanding_white", "Free-standing bathtub", 1, {1.6f, 0.65f, 0.78f}, "white", kWhite, kSteel}}},
      {"shower", "Bathroom", build_shower,
       {{"glass", "Shower", 0, {0.9f, 2.1f, 0.9f}, "grey", kGlass, kSteel},
        {"curtain_blue", "Shower with curtain", 1, {0.8f, 2.0f, 0.8f}, "blue", kBlue, kSteel}}},
      {"towel", "Bathroom", build_towel,
       {{"hanging_blue", "Hanging towel", 0, {0.5f, 0.7f, 0.06f}, "blue", kBlue, kSteel, 0.9f},
        {"folded_white", "Folded towels", 1, {0.32f, 0.15f, 0.26f}, "white", kWhite, kWhite},
        {"hanging_pink", "Pink towel", 0, {0.4f, 0.6f, 0.05f}, "pink", kPink, kSteel, 1.0f}}},
  };
}

}  // namespace stegnav::scene
