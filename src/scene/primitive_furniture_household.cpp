// Built-in household objects: pillows, shoes, toys, boxes, baskets, trash cans.
#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// A soft cushion: a rounded body over a flatter core. Standing against a
// sofa's back when taller than deep, lying on a bed otherwise.
void build_pillow(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->ellipsoid("pillow", b->main(), {0.0f, 0.5f * h, 0.0f}, {hx, 0.5f * h, hz});
  b->box("pillow", b->main(), {-0.85f * hx, 0.1f * h, -0.55f * hz}, {0.85f * hx, 0.9f * h, 0.55f * hz});
}

// A sole of the trim colour under a heel and a toe of the main colour, toe at +z.
void build_shoe(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  b->box("sole", b->trim(), {-hx, 0.0f, -hz}, {hx, 0.02f, hz});
  b->box("upper", b->main(), {-0.9f * hx, 0.02f, -0.8f * hz}, {0.9f * hx, 0.45f * h, 0.6f * hz});
  b->ellipsoid("upper", b->main(), {0.0f, 0.5f * h, -0.35f * hz}, {hx, 0.5f * h, 0.65f * hz});
  b->ellipsoid("upper", b->main(), {0.0f, 0.25f * h, 0.45f * hz}, {0.9f * hx, 0.25f * h, 0.55f * hz});
}

// shape 0: a teddy bear (body, head, ears, a nose of the trim colour); 1: a
// toy car with black wheels.
void build_toy(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->box("body", b->main(), {-hx, 0.3f * h, -hz}, {hx, 0.7f * h, hz});
    b->box("body", b->main(), {-0.8f * hx, 0.7f * h, -0.5f * hz}, {0.8f * hx, h, 0.3f * hz});
    for (float z : {-0.6f * hz, 0.6f * hz}) {
      b->frustum("wheel", kBlack, {-hx, 0.3f * h, z}, Axis::x, 0.3f * h, 0.3f * h, 2.0f * hx);
    }
    return;
  }
  b->ellipsoid("fur", b->main(), {0.0f, 0.32f * h, 0.0f}, {hx, 0.32f * h, hz});
  b->ellipsoid("fur", b->main(), {0.0f, 0.78f * h, 0.0f}, {0.55f * hx, 0.16f * h, 0.6f * hz});
  for (float sx : {-1.0f, 1.0f}) {
    b->ellipsoid("fur", b->main(), {sx * 0.35f * hx, 0.93f * h, 0.0f}, {0.15f * hx, 0.07f * h, 0.2f * hz});
  }
  b->ellipsoid("nose", b->trim(), {0.0f, 0.78f * h, 0.6f * hz - 0.01f}, {0.02f, 0.02f, 0.01f});
}

// shape 0: a cardboard box taped shut; 1: a storage box under a lid of the trim colour.
void build_box_object(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->box("box", b->main(), {-0.97f * hx, 0.0f, -0.97f * hz}, {0.97f * hx, 0.85f * h, 0.97f * hz});
    b->box("lid", b->trim(), {-hx, 0.85f * h, -hz}, {hx, h, hz});
    return;
  }
  b->box("box", b->main(), {-hx, 0.0f, -hz}, {hx, h - 0.002f, hz});
  b->box("tape", b->trim(), {-0.03f, h - 0.002f, -hz}, {0.03f, h, hz});
}

// shape 0: a round wicker basket with a rim of the trim colour (width =
// depth); 1: a rectangular laundry basket with two handles.
void build_basket(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->box("basket", b->main(), {-0.92f * hx, 0.0f, -hz}, {0.92f * hx, h, hz});
    for (float sx : {-1.0f, 1.0f}) {
      const float x0 = sx > 0 ? 0.92f * hx : -hx;
      b->box("handle", b->trim(), {x0, 0.75f * h, -0.3f * hz}, {x0 + 0.08f * hx, 0.85f * h, 0.3f * hz});
    }
    return;
  }
  b->frustum("basket", b->main(), {0.0f, 0.0f, 0.0f}, Axis::y, 0.8f * hx, hx, 0.9f * h);
  b->frustum("rim", b->trim(), {0.0f, 0.9f * h, 0.0f}, Axis::y, hx, hx, 0.1f * h);
}

// shape 0: a round bin under a lid (width = depth); 1: a square pedal bin.
void build_trashcan(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 1) {
    b->box("bin", b->main(), {-hx, 0.0f, -hz}, {hx, 0.9f * h, hz});
    b->box("lid", b->trim(), {-0.95f * hx, 0.9f * h, -0.95f * hz}, {0.95f * hx, h, 0.95f * hz});
    return;
  }
  b->frustum("bin", b->main(), {0.0f, 0.0f, 0.0f}, Axis::y, 0.85f * hx, hx, 0.92f * h);
  b->frustum("lid", b->trim(), {0.0f, 0.92f * h, 0.0f}, Axis::y, hx, 0.8f * hx, 0.08f * h);
}

}  // namespace

std::vector<PrimitiveKind> household_kinds() {
  return {
      {"pillow", "Bedroom", build_pillow,
       {{"cushion_red", "Red cushion", 0, {0.42f, 0.4f, 0.14f}, "red", kRed, kRed},
        {"cushion_beige", "Beige cushion", 0, {0.45f, 0.42f, 0.15f}, "beige", kBeige, kBeige},
        {"cushion_blue", "Blue cushion", 0, {0.4f, 0.38f, 0.13f}, "blue", kBlue, kBlue},
        {"cushion_yellow", "Yellow cushion", 0, {0.38f, 0.36f, 0.12f}, "yellow", kYellow, kYellow},
        {"bed_white", "Bed pillow", 1, {0.62f, 0.13f, 0.4f}, "white", kWhite, kWhite},
        {"bed_grey", "Grey bed pillow", 1, {0.58f, 0.12f, 0.38f}, "grey", kGrey, kGrey}}},
      {"shoe", "Miscellaneous", build_shoe,
       {{"black", "Black shoe", 0, {0.1f, 0.11f, 0.28f}, "black", kBlack, kDarkGrey},
        {"brown", "Brown shoe", 0, {0.1f, 0.12f, 0.27f}, "brown", kDarkWood, kBlack},
        {"sneaker_white", "White sneaker", 0, {0.11f, 0.12f, 0.29f}, "white", kWhite, kGrey}}},
      {"toy", "Miscellaneous", build_toy,
       {{"teddy_brown", "Teddy bear", 0, {0.22f, 0.3f, 0.16f}, "brown", kLightWood, kBlack},
        {"teddy_pink", "Pink plush toy", 0, {0.2f, 0.28f, 0.15f}, "pink", kPink, kBlack},
        {"car_red", "Toy car", 1, {0.12f, 0.1f, 0.2f}, "red", kRed, kBlack},
        {"car_blue", "Blue toy car", 1, {0.13f, 0.1f, 0.22f}, "blue", kBlue, kBlack}}},
      {"box", "Miscellaneous", build_box_object,
       {{"cardboard_brown", "Cardboard box", 0, {0.4f, 0.3f, 0.3f}, "brown", kLightWood, kBeige},
        {"storage_white", "Storage box", 1, {0.4f, 0.25f, 0.3f}, "white", kWhite, kBlue},
        {"small_red", "Small box", 1, {0.2f, 0.12f, 0.15f}, "red", kRed, kWhite}}},
      {"basket", "Miscellaneous", build_basket,
       {{"wicker_brown", "Wicker basket", 0, {0.4f, 0.32f, 0.4f}, "brown", kLightWood, kWood},
        {"laundry_white", "Laundry basket", 1, {0.55f, 0.4f, 0.38f}, "white", kWhite, kGrey},
        {"small_beige", "Small basket", 0, {0.26f, 0.18f, 0.26f}, "beige", kBeige, kWood}}},
      {"trashcan", "Miscellaneous", build_trashcan,
       {{"round_grey", "Trash can", 0, {0.3f, 0.45f, 0.3f}, "grey", kSteel, kDarkGrey},
        {"pedal_white", "Pedal bin", 1, {0.28f, 0.4f, 0.3f}, "white", kWhite, kBlack}}},
  };
}

}  // namespace stegnav::scene
