// Built-in living-room furniture: screens, bookcases, cabinets, pianos, lamps.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// shape 0: a flat TV on a foot; 1: a desk monitor on a stand; 2: an old
// CRT set, a deep box with a screen at the front.
void build_tv(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 2) {
    b->box("case", b->main(), {-hx, 0.0f, -hz}, {hx, h, hz - 0.01f});
    b->box("screen", kBlack, {-0.8f * hx, 0.15f * h, hz - 0.01f}, {0.75f * hx, 0.9f * h, hz});
    return;
  }
  const float foot_h = 0.02f;
  const float neck = b->variant().shape == 1 ? 0.12f : 0.06f;
  b->box("foot", b->trim(), {-0.35f * hx, 0.0f, -hz}, {0.35f * hx, foot_h, hz});
  b->box("neck", b->trim(), {-0.03f, foot_h, -0.04f}, {0.03f, foot_h + neck + 0.05f, -0.01f});
  b->box("frame", b->main(), {-hx, foot_h + neck, -0.01f}, {hx, h, 0.03f});
  b->box("screen", kBlack, {-hx + 0.015f, foot_h + neck + 0.015f, 0.03f}, {hx - 0.015f, h - 0.015f, 0.035f});
}

// Open shelves; the books on them are objects of their own (furnish_rules.cpp).
void build_bookcase(PartBuilder* b) {
  CaseStyle style;
  style.shelves = b->variant().shape == 1 ? 3 : 4;
  build_case(style, b);
}

void build_cabinet(PartBuilder* b) {
  CaseStyle style;
  const bool filing = b->variant().shape == 1;
  style.rows = filing ? 4 : 1;
  style.columns = filing ? 1 : 2;
  style.leg_height_m = filing ? 0.0f : 0.1f;
  build_case(style, b);
}

// shape 0: an upright piano; 1: a grand piano on three legs (keyboard at +z).
void build_piano(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float key_y = 0.72f;
  if (b->variant().shape == 0) {
    const float case_front = hz - 0.28f;
    b->box("case", b->main(), {-hx, 0.0f, -hz}, {hx, h, case_front});
    b->box("keybed", b->main(), {-hx + 0.05f, key_y - 0.06f, case_front}, {hx - 0.05f, key_y, hz});
    b->box("keys", kWhite, {-hx + 0.1f, key_y, case_front}, {hx - 0.1f, key_y + 0.02f, hz - 0.1f});
    for (float sx : {-1.0f, 1.0f}) {
      const float x0 = sx > 0 ? hx - 0.09f : -hx + 0.05f;
      b->box("leg", b->main(), {x0, 0.0f, hz - 0.06f}, {x0 + 0.04f, key_y - 0.06f, hz});
    }
    return;
  }
  const float body_bottom = 0.62f, body_top = 0.95f;
  const float key_front = hz - 0.2f;
  b->box("case", b->main(), {-hx, body_bottom, -hz}, {hx, body_top, key_front});
  b->box("keybed", b->main(), {-hx, body_bottom, key_front}, {hx, key_y, hz});
  b->box("keys", kWhite, {-hx + 0.05f, key_y, key_front}, {hx - 0.05f, key_y + 0.02f, hz - 0.05f});
  b->box("music_stand", b->main(), {-0.3f * hx, body_top, key_front - 0.1f},
         {0.3f * hx, h, key_front - 0.08f});
  b->cylinder("leg", b->main(), {-hx + 0.08f, 0.0f, key_front - 0.1f}, 0.05f, body_bottom);
  b->cylinder("leg", b->main(), {hx - 0.08f, 0.0f, key_front - 0.1f}, 0.05f, body_bottom);
  b->cylinder("leg", b->main(), {0.0f, 0.0f, -hz + 0.15f}, 0.05f, body_bottom);
}

// A desk lamp: a disc foot, an arm leaning forward and a cone head at its end.
void build_desk_lamp(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->cylinder("base", b->trim(), {0.0f, 0.0f, -hz + hx}, hx, 0.03f);
  b->box("arm", b->trim(), {-0.012f, 0.03f, -hz + hx - 0.012f}, {0.012f, h - 0.06f, -hz + hx + 0.012f});
  b->box("arm", b->trim(), {-0.012f, h - 0.08f, -hz + hx}, {0.012f, h - 0.05f, hz - 0.08f});
  b->frustum("shade", b->main(), {0.0f, h - 0.16f, hz - 0.08f}, Axis::y, 0.08f, 0.03f, 0.16f);
}

// shape 0: a floor lamp (disc base, pole, shade); 1: a table lamp with a
// round body under the shade; 2: a desk lamp.
void build_lamp(PartBuilder* b) {
  const float hx = b->hx(), h = b->h();
  if (b->variant().shape == 2) {
    build_desk_lamp(b);
    return;
  }
  const float shade_h = b->variant().shape == 0 ? 0.35f : 0.45f * h;
  const float shade_bottom = h - shade_h;
  if (b->variant().shape == 0) {
    b->cylinder("base", b->trim(), {0.0f, 0.0f, 0.0f}, 0.6f * hx, 0.03f);
    b->cylinder("pole", b->trim(), {0.0f, 0.03f, 0.0f}, 0.012f, shade_bottom + 0.1f - 0.03f);
  } else {
    const float body_r = 0.5f * shade_bottom;
    b->ellipsoid("body", b->trim(), {0.0f, body_r, 0.0f}, {0.5f * hx, body_r, 0.5f * hx});
  }
  b->frustum("shade", b->main(), {0.0f, shade_bottom, 0.0f}, Axis::y, hx, 0.65f * hx, shade_h);
}

}  // namespace

std::vector<PrimitiveKind> living_kinds() {
  return {
      {"tv", "Living room", build_tv,
       {{"flat_black", "Flat TV", 0, {1.23f, 0.78f, 0.24f}, "black", kBlack, kDarkGrey},
        {"monitor_black", "Computer monitor", 1, {0.55f, 0.45f, 0.2f}, "black", kBlack, kDarkGrey},
        {"crt_grey", "CRT television", 2, {0.6f, 0.5f, 0.5f}, "grey", kGrey, kBlack}}},
      {"bookshelf", "Living room", build_bookcase,
       {{"wood_brown", "Bookcase", 0, {0.8f, 1.8f, 0.32f}, "brown", kWood, kWood, 0.0f, 0.0f,
         open_case_shelf_tops(4, 1.8f)},
        {"white", "White bookcase", 1, {0.8f, 1.2f, 0.3f}, "white", kWhite, kWhite, 0.0f, 0.0f,
         open_case_shelf_tops(3, 1.2f)},
        {"wide_brown", "Wide bookcase", 0, {1.2f, 1.8f, 0.34f}, "brown", kDarkWood, kDarkWood, 0.0f, 0.0f,
         open_case_shelf_tops(4, 1.8f)}}},
      {"cabinet", "Living room", build_cabinet,
       {{"wood_brown", "Cabinet", 0, {0.9f, 0.85f, 0.45f}, "brown", kDarkWood, kSteel},
        {"filing_grey", "Filing cabinet", 1, {0.47f, 1.32f, 0.62f}, "grey", kGrey, kDarkGrey},
        {"white", "White cabinet", 0, {0.8f, 0.9f, 0.4f}, "white", kWhite, kSteel}}},
      {"piano", "Living room", build_piano,
       {{"upright_black", "Upright piano", 0, {1.5f, 1.25f, 0.62f}, "black", kBlack, kBlack},
        {"grand_black", "Grand piano", 1, {1.5f, 1.05f, 1.8f}, "black", kBlack, kBlack},
        {"upright_brown", "Wooden upright piano", 0, {1.45f, 1.2f, 0.6f}, "brown", kDarkWood, kDarkWood}}},
      {"lamp", "Lights", build_lamp,
       {{"floor_white", "Floor lamp", 0, {0.42f, 1.6f, 0.42f}, "white", kWhite, kBlack},
        {"table_beige", "Table lamp", 1, {0.3f, 0.5f, 0.3f}, "beige", kBeige, kBlue},
        {"floor_orange", "Orange floor lamp", 0, {0.4f, 1.5f, 0.4f}, "orange", kOrange, kSteel},
        {"table_white", "White table lamp", 1, {0.26f, 0.45f, 0.26f}, "white", kWhite, kGrey},
        {"desk_black", "Desk lamp", 2, {0.18f, 0.45f, 0.36f}, "black", kBlack, kBlack}}},
  };
}

}  // namespace stegnav::scene
