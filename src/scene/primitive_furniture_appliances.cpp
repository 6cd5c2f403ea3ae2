// Built-in kitchen appliances and fittings GOAT-Bench asks for: coffee
// machines, toasters, kettles, dishwashers, kitchen islands.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// A base plate, a water tower at the back under a head reaching forward, and
// a glass carafe on the plate.
void build_coffee_machine(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("base", b->main(), {-hx, 0.0f, -hz}, {hx, 0.04f, hz});
  b->box("body", b->main(), {-hx, 0.04f, -hz}, {hx, h, -0.1f * hz});
  b->box("body", b->main(), {-hx, 0.75f * h, -0.1f * hz}, {hx, h, hz});
  b->cylinder("carafe", kGlass, {0.0f, 0.04f, 0.5f * hz}, 0.4f * hz, 0.45f * h);
  b->box("button", b->trim(), {0.5f * hx, 0.85f * h, hz - 0.005f}, {0.8f * hx, 0.92f * h, hz});
}

// A body with two bread slots on top and a lever at the front.
void build_toaster(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("body", b->main(), {-hx, 0.0f, -hz}, {hx, h - 0.004f, hz});
  for (float z : {-0.55f * hz, 0.15f * hz}) {
    b->box("slot", kBlack, {-0.7f * hx, h - 0.004f, z}, {0.7f * hx, h, z + 0.4f * hz});
  }
  b->box("lever", b->trim(), {0.55f * hx, 0.55f * h, hz - 0.012f}, {0.8f * hx, 0.65f * h, hz});
}

// A round body on a base, a lid and a handle on the right (+x).
void build_kettle(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float r = hz, cx = -hx + r;
  b->cylinder("base", b->trim(), {cx, 0.0f, 0.0f}, r, 0.02f);
  b->frustum("body", b->main(), {cx, 0.02f, 0.0f}, Axis::y, r, 0.75f * r, 0.8f * h);
  b->cylinder("lid", b->trim(), {cx, 0.02f + 0.8f * h, 0.0f}, 0.4f * r, 0.2f * h - 0.02f);
  b->box("handle", b->trim(), {hx - 0.02f, 0.25f * h, -0.01f}, {hx, 0.85f * h, 0.01f});
  b->box("handle", b->trim(), {cx + 0.6f * r, 0.78f * h, -0.01f}, {hx, 0.85f * h, 0.01f});
}

// An under-counter body with a full-height door, a bar handle and a control strip.
void build_dishwasher(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float front = hz - 0.05f;
  b->box("body", b->main(), {-hx, 0.0f, -hz}, {hx, h, front});
  b->box("door", b->main(), {-hx + 0.01f, 0.08f, front}, {hx - 0.01f, h - 0.1f, front + 0.025f});
  b->box("control_panel", kDarkGrey, {-hx + 0.01f, h - 0.09f, front}, {hx - 0.01f, h - 0.01f, front + 0.025f});
  b->box("handle", b->trim(), {-hx + 0.1f, h - 0.17f, front + 0.025f}, {hx - 0.1f, h - 0.14f, hz});
  b->box("plinth", kDarkGrey, {-hx + 0.01f, 0.0f, front}, {hx - 0.01f, 0.07f, front + 0.02f});
}

// A free-standing block of cupboards under a worktop: doors on the front,
// open on neither end.
void build_island(PartBuilder* b) {
  CaseStyle style;
  style.columns = b->variant().shape == 1 ? 2 : 3;
  style.rows = 1;
  style.top_thickness_m = 0.05f;
  build_case(style, b);
}

}  // namespace

std::vector<PrimitiveKind> appliance_kinds() {
  return {
      {"coffee machine", "Kitchen", build_coffee_machine,
       {{"black", "Coffee machine", 0, {0.24f, 0.36f, 0.3f}, "black", kBlack, kRed},
        {"red", "Red coffee machine", 0, {0.22f, 0.34f, 0.28f}, "red", kRed, kBlack},
        {"white", "White coffee maker", 0, {0.25f, 0.38f, 0.3f}, "white", kWhite, kBlack}}},
      {"toaster", "Kitchen", build_toaster,
       {{"steel_grey", "Toaster", 0, {0.28f, 0.2f, 0.16f}, "grey", kSteel, kBlack},
        {"red", "Red toaster", 0, {0.3f, 0.19f, 0.18f}, "red", kRed, kSteel}}},
      {"kettle", "Kitchen", build_kettle,
       {{"white", "Electric kettle", 0, {0.22f, 0.25f, 0.16f}, "white", kWhite, kDarkGrey},
        {"steel_grey", "Steel kettle", 0, {0.24f, 0.24f, 0.17f}, "grey", kSteel, kBlack}}},
      {"dishwasher", "Kitchen", build_dishwasher,
       {{"white", "Dishwasher", 0, {0.6f, 0.85f, 0.62f}, "white", kWhite, kSteel},
        {"steel_grey", "Steel dishwasher", 0, {0.6f, 0.85f, 0.6f}, "grey", kSteel, kBlack}}},
      {"island", "Kitchen", build_island,
       {{"white", "Kitchen island", 0, {1.6f, 0.92f, 0.9f}, "white", kWhite, kDarkGrey},
        {"wood_brown", "Wooden kitchen island", 1, {1.2f, 0.92f, 0.8f}, "brown", kLightWood, kBlack}}},
  };
}

}  // namespace stegnav::scene
