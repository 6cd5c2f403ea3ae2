// Built-in kitchen and laundry furniture: refrigerators, microwaves, stoves,
// ovens, counters, sinks, washing machines.
#include <algorithm>

#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// Depths of an appliance front (in metres): body, doors on it, handles on them.
constexpr float kDoorT = 0.03f;
constexpr float kHandleT = 0.03f;

// The body of an appliance, leaving room for doors and handles at the front.
float appliance_body(PartBuilder* b, float bottom_m = 0.0f) {
  const float front = b->hz() - kDoorT - kHandleT;
  b->box("body", b->main(), {-b->hx(), bottom_m, -b->hz()}, {b->hx(), b->h(), front});
  return front;
}

// A door on the body front over [lo, hi] in x and y, and a bar handle on a door.
void door(PartBuilder* b, const std::string& part, const Vec3f& color, float front, Vec2f lo, Vec2f hi) {
  b->box(part, color, {lo.x(), lo.y(), front}, {hi.x(), hi.y(), front + kDoorT});
}
void handle(PartBuilder* b, float front, Vec2f lo, Vec2f hi) {
  b->box("handle", b->trim(), {lo.x(), lo.y(), front + kDoorT}, {hi.x(), hi.y(), front + kDoorT + kHandleT});
}

// shape 0: freezer on top of the fridge; 1: side by side.
void build_refrigerator(PartBuilder* b) {
  const float hx = b->hx(), h = b->h();
  const float front = appliance_body(b);
  if (b->variant().shape == 1) {
    door(b, "door", b->main(), front, {-hx + 0.01f, 0.05f}, {-0.005f, h - 0.02f});
    door(b, "door", b->main(), front, {0.005f, 0.05f}, {hx - 0.01f, h - 0.02f});
    handle(b, front, {-0.05f, 0.6f}, {-0.03f, 1.4f});
    handle(b, front, {0.03f, 0.6f}, {0.05f, 1.4f});
    return;
  }
  const float split = 0.68f * h;
  door(b, "door", b->main(), front, {-hx + 0.01f, 0.05f}, {hx - 0.01f, split - 0.005f});
  door(b, "door", b->main(), front, {-hx + 0.01f, split + 0.005f}, {hx - 0.01f, h - 0.02f});
  handle(b, front, {hx - 0.08f, split - 0.5f}, {hx - 0.06f, split - 0.1f});
  handle(b, front, {hx - 0.08f, split + 0.08f}, {hx - 0.06f, split + 0.3f});
}

// A box with a dark window door on the left and a control panel on the right.
void build_microwave(PartBuilder* b) {
  const float hx = b->hx(), h = b->h();
  const float front = appliance_body(b);
  const float panel = hx - 0.3f * b->variant().size_m.x();
  door(b, "door", b->main(), front, {-hx + 0.02f, 0.02f}, {panel - 0.01f, h - 0.02f});
  door(b, "window", kBlack, front + 0.005f, {-hx + 0.06f, 0.06f}, {panel - 0.08f, h - 0.06f});
  door(b, "control_panel", kDarkGrey, front, {panel + 0.01f, 0.04f}, {hx - 0.02f, h - 0.04f});
  handle(b, front, {panel - 0.05f, 0.06f}, {panel - 0.03f, h - 0.06f});
}

// An oven door with a window; `top` is its upper edge.
void oven_door(PartBuilder* b, float front, float bottom, float top) {
  const float hx = b->hx();
  door(b, "oven_door", b->main(), front, {-hx + 0.02f, bottom}, {hx - 0.02f, top});
  door(b, "oven_window", kBlack, front + 0.005f, {-hx + 0.1f, bottom + 0.08f}, {hx - 0.1f, top - 0.12f});
  handle(b, front, {-hx + 0.08f, top - 0.07f}, {hx - 0.08f, top - 0.04f});
}

// A cooker: oven below, four burners on top.
void build_stove(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float top = h - 0.02f;
  const float front = b->hz() - kDoorT - kHandleT;
  b->box("body", b->main(), {-hx, 0.0f, -hz}, {hx, top, front});
  oven_door(b, front, 0.1f, top - 0.15f);
  const float rx = 0.45f * hx, rz = 0.45f * (front + hz) * 0.5f;
  const float middle = 0.5f * (front - hz);
  for (float sx : {-1.0f, 1.0f}) {
    for (float sz : {-1.0f, 1.0f}) {
      b->cylinder("burner", kBlack, {sx * rx, top, middle + sz * rz}, b->variant().shape == 1 ? 0.09f : 0.07f,
                  h - top);
    }
  }
  for (int k = 0; k < 4; ++k) {
    const float x = -hx + 0.1f + k * (2.0f * hx - 0.2f) / 3.0f;
    b->box("knob", b->trim(), {x - 0.02f, top - 0.1f, front}, {x + 0.02f, top - 0.06f, hz});
  }
}

// A built-in oven: one door with a window, a control strip above.
void build_oven(PartBuilder* b) {
  const float hx = b->hx(), h = b->h();
  const float front = appliance_body(b);
  oven_door(b, front, 0.02f, h - 0.12f);
  door(b, "control_panel", kDarkGrey, front, {-hx + 0.02f, h - 0.1f}, {hx - 0.02f, h - 0.02f});
}

// A lower cabinet under a worktop: two doors or three drawers.
void build_counter(PartBuilder* b) {
  CaseStyle style;
  style.columns = b->variant().shape == 1 ? 1 : 2;
  style.rows = b->variant().shape == 1 ? 3 : 1;
  style.top_thickness_m = 0.04f;
  build_case(style, b);
}

// A tap at the back: a column and a spout reaching forward, up to the full height.
void faucet(PartBuilder* b, float base_y, float back_z) {
  b->cylinder("faucet", kSteel, {0.0f, base_y, back_z}, 0.015f, b->h() - base_y - 0.02f);
  b->box("faucet", kSteel, {-0.012f, b->h() - 0.03f, back_z - 0.012f}, {0.012f, b->h(), back_z + 0.15f});
}

// shape 0: a kitchen sink cabinet with a steel basin rim in its worktop;
// 1: a bathroom washbasin on a pedestal.
void build_sink(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz();
  if (b->variant().shape == 0) {
    const float counter = 0.9f;
    const float front = hz - 0.04f;
    b->box("cabinet", b->main(), {-hx, 0.08f, -hz}, {hx, counter - 0.04f, front - kDoorT});
    b->box("plinth", kDarkGrey, {-hx + 0.02f, 0.0f, -hz}, {hx - 0.02f, 0.08f, front - 0.04f});
    door(b, "door", b->main(), front - kDoorT, {-hx + 0.01f, 0.1f}, {-0.005f, counter - 0.06f});
    door(b, "door", b->main(), front - kDoorT, {0.005f, 0.1f}, {hx - 0.01f, counter - 0.06f});
    b->box("worktop", b->trim(), {-hx, counter - 0.04f, -hz}, {hx, counter, hz});
    b->box("basin", kSteel, {-0.6f * hx, counter, -0.6f * hz}, {0.6f * hx, counter + 0.01f, 0.7f * hz});
    faucet(b, counter, -hz + 0.05f);
    return;
  }
  const float basin_bottom = 0.68f;
  b->frustum("pedestal", b->main(), {0.0f, 0.0f, -0.2f * hz}, Axis::y, 0.12f, 0.08f, basin_bottom);
  b->box("basin", b->main(), {-hx, basin_bottom, -hz}, {hx, 0.85f, hz});
  faucet(b, 0.85f, -hz + 0.04f);
}

// A box with a round door at the front and a control strip on top.
void build_washing_machine(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float front = appliance_body(b);
  const float cy = 0.45f * h;
  const float r = 0.36f * std::min(2.0f * hx, h);
  b->frustum("door_ring", b->trim(), {0.0f, cy, front}, Axis::z, r, r, kDoorT);
  b->frustum("door_glass", kBlack, {0.0f, cy, front + kDoorT}, Axis::z, 0.75f * r, 0.7f * r,
             hz - front - kDoorT);
  door(b, "control_panel", kDarkGrey, front, {-hx + 0.02f, h - 0.12f}, {hx - 0.02f, h - 0.02f});
}

}  // namespace

std::vector<PrimitiveKind> kitchen_kinds() {
  return {
      {"refrigerator", "Kitchen", build_refrigerator,
       {{"white", "Refrigerator", 0, {0.7f, 1.8f, 0.7f}, "white", kWhite, kSteel},
        {"steel_grey", "Side-by-side refrigerator", 1, {0.9f, 1.8f, 0.75f}, "grey", kSteel, kDarkGrey},
        {"black", "Black refrigerator", 0, {0.6f, 1.85f, 0.66f}, "black", kBlack, kSteel}}},
      {"microwave", "Kitchen", build_microwave,
       {{"white", "Microwave", 0, {0.5f, 0.3f, 0.38f}, "white", kWhite, kSteel},
        {"black", "Black microwave", 0, {0.48f, 0.28f, 0.4f}, "black", kBlack, kSteel}}},
      {"stove", "Kitchen", build_stove,
       {{"white", "Cooker", 0, {0.6f, 0.9f, 0.6f}, "white", kWhite, kBlack},
        {"steel_grey", "Steel cooker", 1, {0.9f, 0.92f, 0.62f}, "grey", kSteel, kBlack}}},
      {"oven", "Kitchen", build_oven,
       {{"steel_grey", "Built-in oven", 0, {0.6f, 0.6f, 0.56f}, "grey", kSteel, kBlack},
        {"black", "Black oven", 0, {0.6f, 0.6f, 0.56f}, "black", kBlack, kSteel}}},
      {"kitchen counter", "Kitchen", build_counter,
       {{"white", "Kitchen counter", 0, {1.2f, 0.9f, 0.62f}, "white", kWhite, kDarkGrey},
        {"wood_brown", "Wooden kitchen counter", 1, {0.6f, 0.9f, 0.62f}, "brown", kLightWood, kBlack}}},
      {"sink", "Kitchen", build_sink,
       {{"kitchen_white", "Kitchen sink", 0, {0.8f, 1.15f, 0.62f}, "white", kWhite, kDarkGrey},
        {"bathroom_white", "Washbasin", 1, {0.56f, 1.05f, 0.45f}, "white", kWhite, kSteel}}},
      {"washing machine", "Kitchen", build_washing_machine,
       {{"white", "Washing machine", 0, {0.6f, 0.85f, 0.6f}, "white", kWhite, kGrey},
        {"grey", "Grey washing machine", 0, {0.6f, 0.85f, 0.62f}, "grey", kGrey, kDarkGrey}}},
  };
}

}  // namespace stegnav::scene
