// The U-shaped stairs between storeys (see stairs.hpp for the layout).
#include "stegnav/scene/stairs.hpp"

#include <cmath>

namespace stegnav::scene {
namespace {

Box3f make_box(float x0, float y0, float z0, float x1, float y1, float z1) {
  Box3f box;
  box.min_m = Vec3f(x0, y0, z0);
  box.max_m = Vec3f(x1, y1, z1);
  return box;
}

// The stair room's interior across x: flight A, the divider, flight B.
struct Lanes {
  float a0, a1, b0, b1;  // flight A on [a0, a1], flight B on [b0, b1], the divider between
};

Lanes lanes(const Rect2& well, float wall_thickness_m) {
  const float in0 = well.x0 + 0.5f * wall_thickness_m, in1 = well.x1 - 0.5f * wall_thickness_m;
  const float flight = 0.5f * (in1 - in0 - kStairDivider_m);
  return {in0, in0 + flight, in1 - flight, in1};
}

}  // namespace

int rises_per_flight(float storey_height_m) {
  return static_cast<int>(std::ceil(storey_height_m / (2.0f * kMaxRise_m) - 1e-4f));
}

float stairwell_depth_m(float storey_height_m) {
  const float depth = kStairEntry_m + (rises_per_flight(storey_height_m) - 1) * kStairTread_m + kStairLanding_m + 0.05f;
  return std::ceil(depth / 0.05f - 1e-3f) * 0.05f;
}

std::vector<StairPart> stair_parts(const FloorPlan& plan, float wall_thickness_m) {
  std::vector<StairPart> parts;
  if (plan.storeys < 2) return parts;
  const Rect2& well = plan.stairwell;
  const Lanes lane = lanes(well, wall_thickness_m);
  const float foot = well.z0 + kStairEntry_m;  // where both flights meet the entry zone
  const int n = rises_per_flight(plan.storey_height_m);
  const float rise = plan.storey_height_m / (2.0f * static_cast<float>(n));
  const float landing_z0 = foot + (n - 1) * kStairTread_m;
  const float landing_z1 = well.z1 - 0.5f * wall_thickness_m;
  for (int k = 0; k + 1 < plan.storeys; ++k) {
    const float y = plan.floor_y(k);
    auto bottom = [&](float top) { return k == 0 ? y : top - kSlab_m; };
    for (int i = 1; i < n; ++i) {  // flight A climbs +z
      const float top = y + i * rise;
      const float z0 = foot + (i - 1) * kStairTread_m;
      parts.push_back({StairPart::Kind::stair, k, make_box(lane.a0, bottom(top), z0, lane.a1, top, z0 + kStairTread_m)});
    }
    const float landing = y + n * rise;
    parts.push_back({StairPart::Kind::stair, k, make_box(lane.a0, bottom(landing), landing_z0, lane.b1, landing, landing_z1)});
    for (int j = 1; j < n; ++j) {  // flight B climbs -z from the landing
      const float top = landing + j * rise;
      const float z0 = foot + (n - 1 - j) * kStairTread_m;
      parts.push_back({StairPart::Kind::stair, k, make_box(lane.b0, bottom(top), z0, lane.b1, top, z0 + kStairTread_m)});
    }
    parts.push_back({StairPart::Kind::divider, k,
                     make_box(lane.a1, y, foot, lane.b0, plan.floor_y(k + 1), landing_z0)});
  }
  // the top storey: railings across the head of flight A and along the divider
  const int top = plan.storeys - 1;
  const float y = plan.floor_y(top);
  parts.push_back({StairPart::Kind::railing, top, make_box(lane.a0, y, foot, lane.a1, y + kRailingHeight_m, foot + 0.05f)});
  parts.push_back({StairPart::Kind::railing, top,
                   make_box(lane.a1, y, foot, lane.b0, y + kRailingHeight_m, landing_z0)});
  return parts;
}

Rect2 stair_room_floor(const FloorPlan& plan, int storey) {
  Rect2 floor = plan.stairwell;
  if (storey > 0) floor.z1 = floor.z0 + kStairEntry_m;
  return floor;
}

Rect2 stair_room_ceiling(const FloorPlan& plan, int storey, float wall_thickness_m) {
  Rect2 ceiling = plan.stairwell.inflated(-0.5f * wall_thickness_m);
  if (storey + 1 < plan.storeys) ceiling.z1 = plan.stairwell.z0 + kStairEntry_m;
  return ceiling;
}

}  // namespace stegnav::scene
