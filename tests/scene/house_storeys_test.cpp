// Houses of several storeys: the plan on every storey, the stairs between
// them, and a navmesh that joins them.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <queue>

#include "stegnav/scene/furnish_house.hpp"
#include "stegnav/scene/house_generator.hpp"
#include "stegnav/scene/stairs.hpp"
#include "stegnav/sim/navmesh.hpp"
#include "stegnav/sim/navmesh_raster.hpp"

namespace stegnav::test {
namespace {

using namespace stegnav::scene;

// Rooms of the storey reachable through doors from `from`, the stair room's door included.
size_t reachable_on_storey(const FloorPlan& plan, int storey, int from) {
  std::map<int, bool> seen{{from, true}};
  std::queue<int> open;
  open.push(from);
  while (!open.empty()) {
    const int room = open.front();
    open.pop();
    for (const Door& door : plan.doors) {
      if (door.storey != storey) continue;
      const int other = door.room_a == room ? door.room_b : door.room_b == room ? door.room_a : -1;
      if (other >= 0 && !seen[other]) {
        seen[other] = true;
        open.push(other);
      }
    }
  }
  size_t count = 0;
  for (const auto& [room, yes] : seen) count += yes ? 1 : 0;
  return count;
}

GeneratorConfig storeys(int n) {
  GeneratorConfig config;
  config.plan.min_rooms = 6;
  config.plan.max_rooms = 8;
  config.plan.storey_weights.assign(static_cast<size_t>(n), 0.0f);
  config.plan.storey_weights.back() = 1.0f;
  return config;
}

}  // namespace

TEST_CASE("house plans: every storey tiles the footprint round one stairwell", "[floor_plan]") {
  FloorPlanConfig config;
  for (int n : {2, 3}) {
    for (std::uint64_t seed = 1; seed <= 15; ++seed) {
      std::mt19937_64 rng(seed);
      const FloorPlan plan = make_house_plan(config, n, 2.7f, &rng);
      INFO(n << " storeys, seed " << seed);
      REQUIRE(plan.storeys == n);
      REQUIRE(plan.stair_rooms.size() == static_cast<size_t>(n));
      CHECK(plan.stairwell.depth_z() == Approx(stairwell_depth_m(2.7f)));
      for (int k = 0; k < n; ++k) {
        float area = 0.0f;
        size_t rooms = 0;
        for (const Room& room : plan.rooms) {
          if (room.storey != k) continue;
          ++rooms;
          area += room.rect.area();
          CHECK(std::min(room.rect.width_x(), room.rect.depth_z()) >= 2.2f - 1e-3f);
        }
        CHECK(area == Approx(plan.footprint.area()).epsilon(1e-4));
        const Room& stairs = plan.rooms.at(plan.stair_rooms[k]);
        CHECK(stairs.type == RoomType::stairs);
        CHECK(stairs.storey == k);
        CHECK(stairs.rect.x0 == plan.stairwell.x0);
        CHECK(stairs.rect.z0 == plan.stairwell.z0);
        // one door into the stair room, from a hallway; every room of the storey reachable
        int stair_doors = 0;
        for (const Door& door : plan.doors) {
          if (door.room_a != stairs.region_id && door.room_b != stairs.region_id) continue;
          ++stair_doors;
          const int other = door.room_a == stairs.region_id ? door.room_b : door.room_a;
          CHECK(plan.rooms.at(other).type == RoomType::hallway);
          CHECK(door.storey == k);
        }
        CHECK(stair_doors == 1);
        CHECK(reachable_on_storey(plan, k, stairs.region_id) == rooms);
      }
      // the ground floor has the living room; region ids run in order
      bool living = false;
      for (size_t i = 0; i < plan.rooms.size(); ++i) {
        CHECK(plan.rooms[i].region_id == static_cast<int>(i));
        living = living || (plan.rooms[i].storey == 0 && plan.rooms[i].type == RoomType::living_room);
      }
      CHECK(living);
    }
  }
}

TEST_CASE("stairs: rises a 0.1 m climb takes, headroom over every flight", "[floor_plan]") {
  std::mt19937_64 rng(4);
  const FloorPlan plan = make_house_plan(FloorPlanConfig{}, 3, 2.7f, &rng);
  const std::vector<StairPart> parts = stair_parts(plan, 0.1f);
  std::map<int, std::vector<Box3f>> steps;  // per storey, its steps and landing
  for (const StairPart& part : parts) {
    if (part.kind == StairPart::Kind::stair) steps[part.storey].push_back(part.box_m);
  }
  REQUIRE(steps.size() == 2);  // none up from the top storey
  for (const auto& [storey, boxes] : steps) {
    // climbing flight A, the landing, then flight B, every rise is small
    float last = plan.floor_y(storey);
    for (const Box3f& box : boxes) {
      CHECK(box.max_m.y() - last <= kMaxRise_m + 1e-4f);
      CHECK(box.max_m.y() > last);
      last = box.max_m.y();
    }
    CHECK(plan.floor_y(storey + 1) - last <= kMaxRise_m + 1e-4f);
    for (const Box3f& box : boxes) {
      CHECK(box.min_m.x() >= plan.stairwell.x0);
      CHECK(box.max_m.x() <= plan.stairwell.x1);
      CHECK(box.min_m.z() >= plan.stairwell.z0 + kStairEntry_m - 1e-4f);
      CHECK(box.max_m.z() <= plan.stairwell.z1);
    }
  }
  // a step of the upper stair over one of the lower leaves 1.5 m and more
  for (const Box3f& upper : steps[1]) {
    for (const Box3f& lower : steps[0]) {
      const bool over = upper.min_m.x() < lower.max_m.x() && lower.min_m.x() < upper.max_m.x() &&
                        upper.min_m.z() < lower.max_m.z() && lower.min_m.z() < upper.max_m.z();
      if (over) CHECK(upper.min_m.y() - lower.max_m.y() >= 1.5f);
    }
  }
}

TEST_CASE("house generator: two storeys the navmesh joins by the stairs", "[house]") {
  const FurnitureCatalog catalog = make_generator_catalog(storeys(2));
  const GeneratedHouse h = generate_house(3, storeys(2), catalog);
  REQUIRE(h.validation.ok());
  REQUIRE(h.layout.plan.storeys == 2);
  CHECK(h.info.storeys == 2);
  CHECK(h.info.storey_height_m == Approx(2.7));
  // objects stand on their own storey's floor or above it
  for (const PlacedObject& object : h.layout.objects) {
    const int storey = h.layout.plan.rooms.at(object.region_id).storey;
    CHECK(object.base_m.y() >= h.layout.plan.floor_y(storey) - 1e-4f);
    CHECK(object.base_m.y() < h.layout.plan.floor_y(storey) + 2.6f);
  }
  // a point on each storey's floor, both on the largest island, a path between them
  REQUIRE(h.validation.navmesh);
  const sim::NavMesh& navmesh = *h.validation.navmesh;
  std::map<int, Vec3f> floor_point;
  const sim::NavMeshRaster raster(navmesh, sim::NavLattice::covering(navmesh.bounds_m(), 0.1));
  raster.for_each([&](int i, int j, const sim::NavSample& sample) {
    const Vec3f p = raster.position_m(i, j, sample);
    if (sample.island != 0) return;
    for (int k = 0; k < 2; ++k) {
      if (std::abs(p.y() - h.layout.plan.floor_y(k)) < 0.1f && !floor_point.count(k)) floor_point[k] = p;
    }
  });
  REQUIRE(floor_point.size() == 2);
  sim::NavMeshQuery query(h.validation.navmesh);
  const std::optional<double> up = query.distance(floor_point[0], floor_point[1]);
  REQUIRE(up.has_value());
  // the stairs are no shortcut: the path is longer than climbing straight up
  CHECK(*up > 2.7 + 4.0);
  // storeys furnished apart: the same generator state gives the same layout
  std::mt19937_64 a(5), b(5);
  const HouseLayout la = furnish_house(h.layout.plan, catalog, FurnishConfig{}, &a);
  const HouseLayout lb = furnish_house(h.layout.plan, catalog, FurnishConfig{}, &b);
  REQUIRE(la.objects.size() == lb.objects.size());
  for (size_t i = 0; i < la.objects.size(); ++i) CHECK(la.objects[i].base_m == lb.objects[i].base_m);
}

}  // namespace stegnav::test
