#include "primitive_builder.hpp"

#include <algorithm>

namespace stegnav::scene {
namespace {

// Segments of round parts: a multiple of 4, so their bounds are exact.
constexpr int kRoundSegments = 16;
constexpr int kEllipsoidSlices = 16;
constexpr int kEllipsoidStacks = 8;

}  // namespace

PartBuilder::PartBuilder(const PrimitiveVariant& variant) : variant_(variant) {}

std::uint32_t PartBuilder::material(const std::string& part, const Vec3f& color) {
  auto it = materials_.find(part);
  if (it != materials_.end()) return it->second;
  const std::uint32_t index = append_material(&mesh_, part, color);
  materials_.emplace(part, index);
  return index;
}

void PartBuilder::box(const std::string& part, const Vec3f& color, const Vec3f& min_m, const Vec3f& max_m) {
  append_box(&mesh_, min_m, max_m, material(part, color));
}

void PartBuilder::cylinder(const std::string& part, const Vec3f& color, const Vec3f& base_center_m,
                           float radius_m, float height_m) {
  append_cylinder(&mesh_, base_center_m, Axis::y, radius_m, height_m, kRoundSegments, material(part, color));
}

void PartBuilder::frustum(const std::string& part, const Vec3f& color, const Vec3f& base_center_m, Axis axis,
                          float bottom_radius_m, float top_radius_m, float length_m) {
  append_frustum(&mesh_, base_center_m, axis, bottom_radius_m, top_radius_m, length_m, kRoundSegments,
                 material(part, color));
}

void PartBuilder::ellipsoid(const std::string& part, const Vec3f& color, const Vec3f& center_m,
                            const Vec3f& radii_m) {
  append_ellipsoid(&mesh_, center_m, radii_m, kEllipsoidSlices, kEllipsoidStacks, material(part, color));
}

void PartBuilder::corner_legs(const std::string& part, const Vec3f& color, float x_m, float z_m,
                              float thickness_m, float top_m, bool round) {
  const float r = 0.5f * thickness_m;
  for (float sx : {-1.0f, 1.0f}) {
    for (float sz : {-1.0f, 1.0f}) {
      const Vec3f center(sx * (x_m - r), 0.0f, sz * (z_m - r));
      if (round) {
        cylinder(part, color, center, r, top_m);
      } else {
        box(part, color, center - Vec3f(r, 0.0f, r), center + Vec3f(r, top_m, r));
      }
    }
  }
}

namespace {

// The carcass box of a case: x in [-x, x], y in [bottom, top], z in [back, front].
struct Carcass {
  float x = 0.0f, bottom = 0.0f, top = 0.0f, back = 0.0f, front = 0.0f;
};

// Back, sides and shelves (the bottom and top boards included) of an open case.
void add_shelves(const Carcass& c, int shelves, PartBuilder* b) {
  const float t = 0.02f;  // board thickness (in metres)
  b->box("carcass", b->main(), {-c.x, c.bottom, c.back}, {c.x, c.top, c.back + t});
  b->box("carcass", b->main(), {-c.x, c.bottom, c.back}, {-c.x + t, c.top, c.front});
  b->box("carcass", b->main(), {c.x - t, c.bottom, c.back}, {c.x, c.top, c.front});
  for (int s = 0; s <= shelves + 1; ++s) {
    const float y = c.bottom + (c.top - c.bottom - t) * s / (shelves + 1);
    b->box("shelf", b->main(), {-c.x + t, y, c.back + t}, {c.x - t, y + t, c.front});
  }
}

// A handle on the front [lo, hi] (x, y), standing out from z0 to z1: doors
// side by side get vertical bars by their meeting edges, drawers a bar (or a
// knob) near their top edge.
void add_handle(const CaseStyle& style, int column, const Vec2f& lo, const Vec2f& hi, float z0, float z1,
                PartBuilder* b) {
  const bool doors = style.rows == 1 && style.columns > 1;
  Vec2f center(0.5f * (lo.x() + hi.x()), hi.y() - std::min(0.06f, 0.3f * (hi.y() - lo.y())));
  Vec2f half(0.06f, 0.008f);
  if (doors) {
    center = Vec2f(column % 2 == 0 ? hi.x() - 0.05f : lo.x() + 0.05f, 0.5f * (lo.y() + hi.y()));
    half = Vec2f(0.008f, 0.06f);
  }
  if (style.round_knobs) half = Vec2f(0.012f, 0.012f);
  b->box("handle", b->trim(), {center.x() - half.x(), center.y() - half.y(), z0},
         {center.x() + half.x(), center.y() + half.y(), z1});
}

// rows x columns of fronts with small gaps, each with its handle, in front of the carcass.
void add_fronts(const CaseStyle& style, const Carcass& c, float front_t, PartBuilder* b) {
  const float gap = 0.006f;
  const float cell_w = 2.0f * c.x / style.columns;
  const float cell_h = (c.top - c.bottom) / style.rows;
  for (int r = 0; r < style.rows; ++r) {
    for (int col = 0; col < style.columns; ++col) {
      const Vec2f lo(-c.x + col * cell_w + gap, c.bottom + r * cell_h + gap);
      const Vec2f hi(lo.x() + cell_w - 2.0f * gap, lo.y() + cell_h - 2.0f * gap);
      b->box("front", b->main(), {lo.x(), lo.y(), c.front}, {hi.x(), hi.y(), c.front + 0.5f * front_t});
      add_handle(style, col, lo, hi, c.front + 0.5f * front_t, c.front + front_t, b);
    }
  }
}

}  // namespace

void build_case(const CaseStyle& style, PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float front_t = 0.02f;  // fronts and handles stand this far out of the carcass
  const bool worktop = style.top_thickness_m > 0.0f;
  const float inset = worktop ? 0.02f : 0.0f;  // a worktop overhangs the carcass
  const bool open = style.shelves > 0;
  Carcass c;
  c.x = hx - inset;
  c.back = -hz + inset;
  c.front = open ? hz - inset : hz - inset - front_t;
  c.top = h - style.top_thickness_m;
  // support: four legs, or a plinth recessed under the carcass
  if (style.leg_height_m > 0.0f) {
    b->corner_legs("leg", b->trim(), c.x, hz - inset, 0.04f, style.leg_height_m, true);
    c.bottom = style.leg_height_m;
  } else {
    c.bottom = 0.08f;
    b->box("plinth", b->trim(), {-c.x + 0.03f, 0.0f, c.back}, {c.x - 0.03f, c.bottom, c.front - 0.04f});
  }
  if (worktop) b->box("worktop", b->trim(), {-hx, c.top, -hz}, {hx, h, hz});
  if (open) {
    add_shelves(c, style.shelves, b);
    return;
  }
  b->box("carcass", b->main(), {-c.x, c.bottom, c.back}, {c.x, c.top, c.front});
  add_fronts(style, c, front_t, b);
}

}  // namespace stegnav::scene

namespace stegnav::scene {

std::vector<float> open_case_shelf_tops(int shelves, float height_m) {
  // as add_shelves lays out the boards of a case on a plinth (build_case)
  const float t = 0.02f, bottom = 0.08f;
  std::vector<float> tops;
  for (int s = 0; s <= shelves; ++s) tops.push_back(bottom + (height_m - bottom - t) * s / (shelves + 1) + t);
  return tops;
}

}  // namespace stegnav::scene
