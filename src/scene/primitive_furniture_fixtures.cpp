// Built-in wall fittings: shower dials and clothes hanger rods (GOAT-Bench
// goals), light switches, sockets, vents, thermostats and wall lamps.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// A round wall plate (width = height), a knob of the trim colour and a lever on it.
void build_shower_dial(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz();
  b->frustum("plate", b->main(), {0.0f, hx, -hz}, Axis::z, hx, hx, 0.012f);
  b->frustum("knob", b->trim(), {0.0f, hx, -hz + 0.012f}, Axis::z, 0.35f * hx, 0.3f * hx, 2.0f * hz - 0.012f);
  b->box("lever", b->trim(), {-0.012f, hx, hz - 0.015f}, {0.012f, 1.7f * hx, hz});
}

// A rod along the wall held out on two brackets (on the wall, at elevation_m).
void build_clothes_hanger_rod(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float r = 0.015f;
  for (float sx : {-1.0f, 1.0f}) {
    const float x0 = sx > 0 ? hx - 0.02f : -hx;
    b->box("bracket", b->trim(), {x0, 0.0f, -hz}, {x0 + 0.02f, h, hz});
  }
  // the rod's axis in the middle of the height, near the front
  b->frustum("rod", b->main(), {-hx + 0.02f, 0.5f * h, hz - 0.03f}, Axis::x, r, r, 2.0f * hx - 0.04f);
}

// A plate flat on the wall (the full size) with `parts` small things on it
// of the trim colour: a switch's rocker, a socket's holes.
void build_wall_plate(PartBuilder* b, int parts, float part_w, float part_h) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("plate", b->main(), {-hx, 0.0f, -hz}, {hx, h, hz - 0.004f});
  for (int k = 0; k < parts; ++k) {
    const float cy = h * (k + 1) / (parts + 1);
    b->box("part", b->trim(), {-0.5f * part_w, cy - 0.5f * part_h, hz - 0.004f}, {0.5f * part_w, cy + 0.5f * part_h, hz});
  }
}
void build_light_switch(PartBuilder* b) { build_wall_plate(b, 1, 0.45f * b->hx() * 2.0f, 0.35f * b->h()); }
void build_outlet(PartBuilder* b) { build_wall_plate(b, 2, 0.35f * b->hx() * 2.0f, 0.2f * b->h()); }
void build_thermostat(PartBuilder* b) { build_wall_plate(b, 1, 0.7f * b->hx() * 2.0f, 0.3f * b->h()); }

// A grille: a frame with slats across.
void build_vent(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("frame", b->main(), {-hx, 0.0f, -hz}, {hx, h, hz - 0.006f});
  for (int k = 1; k <= 4; ++k) {
    const float y = h * k / 5.0f;
    b->box("slat", b->trim(), {-0.9f * hx, y - 0.008f, hz - 0.006f}, {0.9f * hx, y + 0.008f, hz});
  }
}

// A wall plate the full height, an arm out from it and a shade over the
// arm's end reaching the top and the front.
void build_wall_lamp(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("plate", b->trim(), {-0.04f, 0.0f, -hz}, {0.04f, h, -hz + 0.02f});
  b->box("arm", b->trim(), {-0.012f, 0.45f * h, -hz + 0.02f}, {0.012f, 0.5f * h, hz - hx});
  b->frustum("shade", b->main(), {0.0f, 0.35f * h, hz - hx}, Axis::y, 0.6f * hx, hx, 0.65f * h);
}

}  // namespace

std::vector<PrimitiveKind> fixture_kinds() {
  return {
      {"shower dial", "Bathroom", build_shower_dial,
       {{"chrome_grey", "Shower dial", 0, {0.14f, 0.14f, 0.07f}, "grey", kSteel, kSteel, 1.05f},
        {"white", "White shower dial", 0, {0.16f, 0.16f, 0.07f}, "white", kWhite, kSteel, 1.1f}}},
      {"clothes hanger rod", "Bedroom", build_clothes_hanger_rod,
       {{"steel_grey", "Clothes hanger rod", 0, {1.0f, 0.04f, 0.3f}, "grey", kSteel, kSteel, 1.65f},
        {"wood_brown", "Wooden clothes rail", 0, {0.8f, 0.04f, 0.32f}, "brown", kWood, kWood, 1.6f}}},
      {"light switch", "Living room", build_light_switch,
       {{"white", "Light switch", 0, {0.08f, 0.12f, 0.02f}, "white", kWhite, kBeige, 1.15f},
        {"black", "Black light switch", 0, {0.08f, 0.12f, 0.02f}, "black", kBlack, kDarkGrey, 1.2f}}},
      {"outlet", "Living room", build_outlet,
       {{"white", "Socket", 0, {0.08f, 0.14f, 0.02f}, "white", kWhite, kDarkGrey, 0.3f},
        {"beige", "Beige socket", 0, {0.08f, 0.14f, 0.02f}, "beige", kBeige, kDarkGrey, 0.35f}}},
      {"vent", "Living room", build_vent,
       {{"white", "Air vent", 0, {0.3f, 0.15f, 0.02f}, "white", kWhite, kGrey, 0.2f},
        {"grey", "High air vent", 0, {0.4f, 0.2f, 0.02f}, "grey", kGrey, kDarkGrey, 2.2f}}},
      {"thermostat", "Living room", build_thermostat,
       {{"white", "Thermostat", 0, {0.12f, 0.12f, 0.03f}, "white", kWhite, kBlack, 1.4f},
        {"black", "Black thermostat", 0, {0.1f, 0.14f, 0.03f}, "black", kBlack, kGreen, 1.45f}}},
      {"wall lamp", "Lights", build_wall_lamp,
       {{"brass_yellow", "Wall lamp", 0, {0.22f, 0.3f, 0.22f}, "yellow", kYellow, kSteel, 1.7f},
        {"white", "White wall lamp", 0, {0.2f, 0.28f, 0.2f}, "white", kWhite, kDarkGrey, 1.75f}}},
  };
}

}  // namespace stegnav::scene
