// Built-in decoration: plants, vases, rugs, clocks, pictures.
#include <algorithm>

#include "primitive_builder.hpp"

namespace stegnav::scene {
namespace {

using namespace colors;

// A pot of the trim colour and foliage of the main colour. shape 0: one
// bushy crown; 1: a tall plant, a trunk with two crowns; 2: a small plant.
void build_plant(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const int shape = b->variant().shape;
  const float pot_h = shape == 2 ? 0.4f * h : 0.25f * std::min(h, 1.0f);
  const float pot_r = 0.6f * std::min(hx, hz);
  b->frustum("pot", b->trim(), {0.0f, 0.0f, 0.0f}, Axis::y, 0.75f * pot_r, pot_r, pot_h);
  if (shape == 1) {
    // a trunk with a wide lower crown and a narrower one at the top
    const float above = h - pot_h;
    b->cylinder("trunk", kWood, {0.0f, pot_h, 0.0f}, 0.025f, 0.5f * above);
    b->ellipsoid("leaves", b->main(), {0.0f, pot_h + 0.45f * above, 0.0f}, {hx, 0.15f * above, hz});
    b->ellipsoid("leaves", b->main(), {0.0f, h - 0.3f * above, 0.0f}, {0.8f * hx, 0.3f * above, 0.8f * hz});
    return;
  }
  const float crown_r = 0.5f * (h - 0.8f * pot_h);
  b->ellipsoid("leaves", b->main(), {0.0f, h - crown_r, 0.0f}, {hx, crown_r, hz});
}

// shape 0: a tapered body with a flared neck; 1: a round body with a
// straight neck.
void build_vase(PartBuilder* b) {
  const float hx = b->hx(), h = b->h();
  if (b->variant().shape == 0) {
    b->frustum("body", b->main(), {0.0f, 0.0f, 0.0f}, Axis::y, 0.6f * hx, hx, 0.7f * h);
    b->frustum("neck", b->main(), {0.0f, 0.7f * h, 0.0f}, Axis::y, hx, 0.5f * hx, 0.15f * h);
    b->frustum("neck", b->main(), {0.0f, 0.85f * h, 0.0f}, Axis::y, 0.5f * hx, 0.7f * hx, 0.15f * h);
    return;
  }
  const float body_r = 0.35f * h;
  b->ellipsoid("body", b->main(), {0.0f, body_r, 0.0f}, {hx, body_r, hx});
  b->cylinder("neck", b->main(), {0.0f, 1.5f * body_r, 0.0f}, 0.4f * hx, h - 1.5f * body_r);
}

// shape 0: a rectangle; 1: a disc (width = depth).
void build_rug(PartBuilder* b) {
  if (b->variant().shape == 1) {
    b->cylinder("rug", b->main(), {0.0f, 0.0f, 0.0f}, b->hx(), b->h());
    return;
  }
  b->box("rug", b->main(), {-b->hx(), 0.0f, -b->hz()}, {b->hx(), b->h(), b->hz()});
}

// Clock hands on a face (twelve and three o'clock), at z = front.
void clock_hands(PartBuilder* b, const Vec3f& center, float radius, float front) {
  b->box("hands", kBlack, {center.x() - 0.006f, center.y(), front},
         {center.x() + 0.006f, center.y() + 0.8f * radius, front + 0.004f});
  b->box("hands", kBlack, {center.x(), center.y() - 0.006f, front},
         {center.x() + 0.6f * radius, center.y() + 0.006f, front + 0.004f});
}

// shape 0: a round wall clock (width = height); 1: a long-case clock.
void build_clock(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  if (b->variant().shape == 0) {
    const Vec3f center(0.0f, hx, -hz);
    b->frustum("body", b->main(), center, Axis::z, hx, hx, 2.0f * hz - 0.01f);
    b->frustum("face", kWhite, {0.0f, hx, hz - 0.01f}, Axis::z, 0.85f * hx, 0.85f * hx, 0.006f);
    clock_hands(b, {0.0f, hx, 0.0f}, 0.85f * hx, hz - 0.004f);
    return;
  }
  const float face_y = h - 0.25f;
  b->box("case", b->main(), {-hx, 0.0f, -hz}, {hx, h, hz - 0.01f});
  b->frustum("face", kWhite, {0.0f, face_y, hz - 0.01f}, Axis::z, 0.18f, 0.18f, 0.006f);
  clock_hands(b, {0.0f, face_y, 0.0f}, 0.18f, hz - 0.004f);
  b->box("pendulum", kYellow, {-0.05f, 0.6f, hz - 0.01f}, {0.05f, 0.7f, hz - 0.005f});
}

// A canvas of the main colour in a frame of four bars (on the wall).
void build_picture(PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float f = 0.04f;
  b->box("frame", b->trim(), {-hx, 0.0f, -hz}, {hx, f, hz});
  b->box("frame", b->trim(), {-hx, h - f, -hz}, {hx, h, hz});
  b->box("frame", b->trim(), {-hx, f, -hz}, {-hx + f, h - f, hz});
  b->box("frame", b->trim(), {hx - f, f, -hz}, {hx, h - f, hz});
  b->box("canvas", b->main(), {-hx + f, f, -hz}, {hx - f, h - f, hz - 0.01f});
}

}  // namespace

std::vector<PrimitiveKind> decor_kinds() {
  return {
      {"plant", "Living room", build_plant,
       {{"bush_green", "Potted plant", 0, {0.6f, 1.0f, 0.6f}, "green", kGreen, kTerracotta},
        {"tall_green", "Tall plant", 1, {0.5f, 1.7f, 0.5f}, "green", kGreen, kWhite},
        {"small_green", "Small plant", 2, {0.25f, 0.35f, 0.25f}, "green", kGreen, kTerracotta},
        {"flowers_pink", "Pot of flowers", 2, {0.22f, 0.32f, 0.22f}, "pink", kPink, kWhite},
        {"succulent_green", "Succulent", 2, {0.16f, 0.2f, 0.16f}, "green", kGreen, kWhite}}},
      {"vase", "Living room", build_vase,
       {{"blue", "Blue vase", 0, {0.2f, 0.4f, 0.2f}, "blue", kBlue, kBlue},
        {"red", "Red vase", 1, {0.22f, 0.3f, 0.22f}, "red", kRed, kRed},
        {"white", "White vase", 0, {0.16f, 0.35f, 0.16f}, "white", kWhite, kWhite}}},
      {"rug", "Living room", build_rug,
       {{"red", "Rug", 0, {2.0f, 0.01f, 1.4f}, "red", kRed, kRed},
        {"beige", "Beige rug", 0, {1.6f, 0.01f, 1.0f}, "beige", kBeige, kBeige},
        {"round_blue", "Round rug", 1, {1.2f, 0.01f, 1.2f}, "blue", kBlue, kBlue}}},
      {"clock", "Living room", build_clock,
       {{"wall_white", "Wall clock", 0, {0.3f, 0.3f, 0.05f}, "white", kWhite, kBlack, 1.8f},
        {"longcase_brown", "Long-case clock", 1, {0.5f, 2.0f, 0.3f}, "brown", kDarkWood, kYellow}}},
      {"picture", "Living room", build_picture,
       {{"landscape_blue", "Landscape picture", 0, {0.8f, 0.6f, 0.03f}, "blue", kBlue, kWood, 1.3f},
        {"portrait_red", "Portrait picture", 0, {0.5f, 0.7f, 0.03f}, "red", kRed, kBlack, 1.4f},
        {"poster_yellow", "Yellow poster", 0, {0.6f, 0.9f, 0.02f}, "yellow", kYellow, kWhite, 1.2f},
        {"photo_green", "Framed photo", 0, {0.32f, 0.42f, 0.02f}, "green", kGreen, kBlack, 1.45f},
        {"panorama_orange", "Wide painting", 0, {1.1f, 0.5f, 0.03f}, "orange", kOrange, kDarkWood, 1.35f}}},
  };
}

}  // namespace stegnav::scene
