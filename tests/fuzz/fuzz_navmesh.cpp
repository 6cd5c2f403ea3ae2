// habitat-sim .navmesh files (sim::NavMesh::from_bytes). What loads must
// answer queries (random points, distances, steps) without reading out of
// bounds or hanging, and number its islands.
#include <random>

#include "fuzz/fuzz_support.hpp"
#include "stegnav/core/error.hpp"
#include "stegnav/sim/navmesh.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace stegnav;
  std::shared_ptr<const sim::NavMesh> navmesh;
  try {
    navmesh = sim::NavMesh::from_bytes(fuzz::input_text(data, size), "fuzz.navmesh");
  } catch (const Error&) {
    return 0;
  }
  sim::NavMeshQuery query(navmesh);
  std::mt19937_64 random(1);
  const Box3f box = navmesh->bounds_m();
  for (int i = 0; i < 4; ++i) {
    const std::optional<Vec3f> a = query.random_point(&random);
    const Vec3f b = box.empty() ? Vec3f::Zero() : box.center_m();
    if (a) {
      query.distance(*a, b);
      query.try_step(*a, b, i % 2 == 0);
      fuzz::fuzz_require(query.island_of(*a) < static_cast<int>(navmesh->islands().size()), "islands are numbered");
    }
  }
  return 0;
}
