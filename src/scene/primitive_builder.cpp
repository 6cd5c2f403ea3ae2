#include "scene/primitive_builder.hpp"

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

void build_case(const CaseStyle& style, PartBuilder* b) {
  const float hx = b->hx(), hz = b->hz(), h = b->h();
  const float front_t = 0.02f;  // fronts and handles stand this far out of the carcass
  const bool top = style.top_thickness_m > 0.0f;
  const float inset = top ? 0.02f : 0.0f;  // a worktop overhangs the carcass
  const float body_top = h - style.top_thickness_m;
  const float body_bottom = style.leg_height_m;
  const float front_z = hz - inset - front_t;  // the carcass front
  // support: legs, or a plinth recessed under the carcass
  if (style.leg_height_m > 0.0f) {
    b->corner_legs("leg", b->trim(), hx - inset, hz - inset, 0.04f, body_bottom, true);
  }
  const float plinth = style.leg_height_m > 0.0f ? 0.0f : 0.08f;
  if (plinth > 0.0f) b->box("plinth", b->trim(), {-hx + inset + 0.03f, 0.0f, -hz + inset}, {hx - inset - 0.03f, plinth, front_z - 0.04f});
  const float carcass_bottom = body_bottom + plinth;
  const Vec3f lo(-hx + inset, carcass_bottom, -hz + inset);
  if (top) b->box("worktop", b->trim(), {-hx, body_top, -hz}, {hx, h, hz});
  if (style.shelves > 0) {
    // open case: back, sides, top, bottom and shelves
    const float t = 0.02f;
    const float shelf_front = hz - inset;
    b->box("carcass", b->main(), lo, {hx - inset, body_top, -hz + inset + t});
    b->box("carcass", b->main(), lo, {-hx + inset + t, body_top, shelf_front});
    b->box("carcass", b->main(), {hx - inset - t, carcass_bottom, -hz + inset}, {hx - inset, body_top, shelf_front});
    for (int s = 0; s <= style.shelves + 1; ++s) {
      const float y = carcass_bottom + (body_top - carcass_bottom - t) * s / (style.shelves + 1);
      b->box("shelf", b->main(), {-hx + inset + t, y, -hz + inset + t}, {hx - inset - t, y + t, shelf_front});
    }
    return;
  }
  b->box("carcass", b->main(), lo, {hx - inset, body_top, front_z});
  // fronts with a small gap, each with its handle
  const float gap = 0.006f;
  const float cell_w = (2.0f * (hx - inset)) / style.columns;
  const float cell_h = (body_top - carcass_bottom) / style.rows;
  for (int r = 0; r < style.rows; ++r) {
    for (int c = 0; c < style.columns; ++c) {
      const float x0 = -hx + inset + c * cell_w + gap, x1 = x0 + cell_w - 2.0f * gap;
      const float y0 = carcass_bottom + r * cell_h + gap, y1 = y0 + cell_h - 2.0f * gap;
      b->box("front", b->main(), {x0, y0, front_z}, {x1, y1, front_z + 0.5f * front_t});
      const float cx = style.columns > 1 && style.rows == 1 ? (c % 2 == 0 ? x1 - 0.05f : x0 + 0.05f) : 0.5f * (x0 + x1);
      const float cy = style.rows == 1 && style.columns > 1 ? 0.5f * (y0 + y1) : y1 - std::min(0.06f, 0.3f * cell_h);
      const Vec3f half = style.round_knobs ? Vec3f(0.012f, 0.012f, 0.0f) : Vec3f(0.06f, 0.008f, 0.0f);
      const Vec3f along = style.rows == 1 && style.columns > 1 && !style.round_knobs ? Vec3f(0.008f, 0.06f, 0.0f) : half;
      b->box("handle", b->trim(), Vec3f(cx, cy, front_z + 0.5f * front_t) - along,
             Vec3f(cx, cy, front_z + front_t) + along);
    }
  }
}

}  // namespace stegnav::scene
