#include "instance_transfer.hpp"

#include <embree3/rtcore.h>

#include <cmath>
#include <unordered_map>

#include "embree_scene.hpp"
#include <algorithm>

namespace stegnav::sim {
namespace {

std::uint32_t color_key(const Vec3f& c) {
  auto byte = [](float v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  return (byte(c.x()) << 16) | (byte(c.y()) << 8) | byte(c.z());
}

Vec3f centroid(const TriangleMesh& mesh, size_t t) {
  return (mesh.positions_m[mesh.indices[3 * t]] + mesh.positions_m[mesh.indices[3 * t + 1]] +
          mesh.positions_m[mesh.indices[3 * t + 2]]) / 3.0f;
}

std::uint64_t quantized(const Vec3f& p) {
  auto q = [](float v) { return static_cast<std::uint64_t>(std::llround(v * 1000.0f) & 0x1FFFFF); };
  return (q(p.x()) << 42) | (q(p.y()) << 21) | q(p.z());
}

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Vec3f closest_on_triangle(const Vec3f& p, const Vec3f& a, const Vec3f& b, const Vec3f& c) {
  const Vec3f ab = b - a, ac = c - a, ap = p - a;
  const float d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3f bp = p - b;
  const float d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3f cp = p - c;
  const float d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

struct NearestQuery {
  const TriangleMesh* mesh = nullptr;
  std::uint32_t best = RTC_INVALID_GEOMETRY_ID;
  float best_distance = 0.0f;
};

bool nearest_callback(RTCPointQueryFunctionArguments* args) {
  auto* state = static_cast<NearestQuery*>(args->userPtr);
  const TriangleMesh& mesh = *state->mesh;
  const unsigned t = args->primID;
  const Vec3f p(args->query->x, args->query->y, args->query->z);
  const Vec3f q = closest_on_triangle(p, mesh.positions_m[mesh.indices[3 * t]],
                                      mesh.positions_m[mesh.indices[3 * t + 1]],
                                      mesh.positions_m[mesh.indices[3 * t + 2]]);
  const float distance = (q - p).norm();
  if (distance < args->query->radius) {
    args->query->radius = distance;
    state->best = t;
    state->best_distance = distance;
    return true;  // the query radius shrank
  }
  return false;
}

}  // namespace

std::vector<std::uint32_t> semantic_triangle_ids(const TriangleMesh& semantic_mesh,
                                                 const sim::SemanticAnnotations& annotations) {
  std::vector<std::uint32_t> ids(semantic_mesh.triangle_count(), 0);
  if (semantic_mesh.colors.empty()) return ids;
  for (size_t t = 0; t < ids.size(); ++t) {
    const std::uint32_t k0 = color_key(semantic_mesh.colors[semantic_mesh.indices[3 * t]]);
    const std::uint32_t k1 = color_key(semantic_mesh.colors[semantic_mesh.indices[3 * t + 1]]);
    const std::uint32_t k2 = color_key(semantic_mesh.colors[semantic_mesh.indices[3 * t + 2]]);
    const std::uint32_t key = (k1 == k2) ? k1 : k0;  // majority of three (k0 when all differ)
    ids[t] = annotations.id_for_color(key);
  }
  return ids;
}

std::vector<std::uint32_t> transfer_instances(const TriangleMesh& render_mesh,
                                              const TriangleMesh& semantic_mesh,
                                              const std::vector<std::uint32_t>& semantic_ids,
                                              float max_distance_m) {
  std::unordered_map<std::uint64_t, std::uint32_t> by_centroid;
  by_centroid.reserve(semantic_mesh.triangle_count());
  for (size_t t = 0; t < semantic_mesh.triangle_count(); ++t) {
    by_centroid.emplace(quantized(centroid(semantic_mesh, t)), static_cast<std::uint32_t>(t));
  }

  std::vector<std::uint32_t> ids(render_mesh.triangle_count(), 0);
  std::vector<size_t> unmatched;
  for (size_t t = 0; t < ids.size(); ++t) {
    auto it = by_centroid.find(quantized(centroid(render_mesh, t)));
    if (it != by_centroid.end()) {
      ids[t] = semantic_ids[it->second];
    } else {
      unmatched.push_back(t);
    }
  }
  if (unmatched.empty()) return ids;

  // the meshes differ in triangulation: nearest semantic triangle by point query
  const EmbreeScene embree(semantic_mesh, "semantic mesh");
  for (size_t t : unmatched) {
    const Vec3f c = centroid(render_mesh, t);
    RTCPointQuery query;
    query.x = c.x();
    query.y = c.y();
    query.z = c.z();
    query.radius = max_distance_m;
    query.time = 0.0f;
    RTCPointQueryContext context;
    rtcInitPointQueryContext(&context);
    NearestQuery state;
    state.mesh = &semantic_mesh;
    rtcPointQuery(embree.handle(), &query, &context, nearest_callback, &state);
    if (state.best != RTC_INVALID_GEOMETRY_ID) ids[t] = semantic_ids[state.best];
  }
  return ids;
}

}  // namespace stegnav::sim
