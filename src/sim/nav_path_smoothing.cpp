#include "nav_path_smoothing.hpp"

#include <algorithm>

#include "stegnav/core/error.hpp"

namespace stegnav::sim {
namespace {

constexpr int kMaxPasses = 64;
constexpr int kSlideSteps[] = {16, 8, 4, 2, 1};  // pattern-search step sizes (in cells)

using Waypoint = PathWaypoint;

class Smoother {
 public:
  explicit Smoother(const NavGrid& grid) : grid_(grid) {}

  std::vector<Vec3f> run(const std::vector<NavNodeId>& path, const Vec3f& from_m, const Vec3f& to_m) {
    STEGNAV_CHECK(!path.empty(), "smoothing an empty grid path");
    // the sequence to pull: start end, interior cell centres, goal end
    std::vector<Waypoint> head = end_waypoints(path.front(), from_m);
    std::vector<Waypoint> tail = end_waypoints(path.back(), to_m);
    std::reverse(tail.begin(), tail.end());  // node centre first, then the snapped end
    std::vector<Waypoint> sequence{head.back()};
    for (size_t i = 1; i + 1 < path.size(); ++i) sequence.push_back(centre(path[i]));
    sequence.push_back(tail.front());

    head.pop_back();
    std::vector<Waypoint> corners = head;
    pull(sequence, &corners);
    corners.insert(corners.end(), tail.begin() + 1, tail.end());
    refine(&corners);
    wrap_convex_corners(grid_, &corners);

    std::vector<Vec3f> points;
    for (const Waypoint& w : corners) points.push_back(w.pos_m);
    return points;
  }

 private:
  Waypoint centre(NavNodeId node) const { return {node, grid_.position_of(node), false}; }

  // One or two fixed waypoints for an end: the point itself when it lies in
  // its node's column, else the point and the node's centre (start order).
  std::vector<Waypoint> end_waypoints(NavNodeId node, const Vec3f& p_m) const {
    int x = 0, z = 0;
    const Vec3f on_floor(p_m.x(), grid_.floor_height_m(node), p_m.z());
    if (grid_.column_at(p_m, &x, &z) && x == grid_.column_x(node) && z == grid_.column_z(node)) {
      return {{node, on_floor, true}};
    }
    Waypoint inside = centre(node);
    inside.fixed = true;
    return {{kNoNavNode, on_floor, true}, inside};
  }

  bool visible(const Waypoint& a, const Waypoint& b) const { return waypoint_sees(grid_, a, b); }

  // Greedy string pulling: from the anchor, the furthest waypoint of the
  // sequence still in sight becomes the next corner. Where an off-centre end
  // is not in sight of its grid neighbour, the path goes through cell centres
  // (neighbouring centres always see each other).
  void pull(const std::vector<Waypoint>& sequence, std::vector<Waypoint>* out) const {
    Waypoint anchor = sequence.front();
    out->push_back(anchor);
    size_t last = 0;            // furthest waypoint in sight of the anchor
    bool last_is_anchor = true;
    for (size_t i = 1; i < sequence.size(); ++i) {
      if (visible(anchor, sequence[i])) {
        last = i, last_is_anchor = false;
        continue;
      }
      if (!last_is_anchor) {
        anchor = sequence[last];
        out->push_back(anchor);
        if (visible(anchor, sequence[i])) {
          last = i, last_is_anchor = false;
          continue;
        }
      }
      for (const Waypoint& via : {centre(anchor.node), centre(sequence[i].node)}) {
        if (via.pos_m == anchor.pos_m) continue;
        STEGNAV_CHECK(visible(anchor, via), "neighbouring nav cells do not see each other");
        anchor = via;
        out->push_back(anchor);
      }
      STEGNAV_CHECK(visible(anchor, sequence[i]), "nav cell centre does not see a point in its cell");
      last = i, last_is_anchor = false;
    }
    if (!last_is_anchor) out->push_back(sequence[last]);
  }

  static double length(const Waypoint& a, const Waypoint& b) { return (a.pos_m - b.pos_m).norm(); }

  // Drops corners their neighbours see past and slides the others over cell
  // centres (step 16, 8, ..., 1 cells) while the polyline gets shorter.
  void refine(std::vector<Waypoint>* corners) const {
    std::vector<Waypoint>& w = *corners;
    for (int pass = 0; pass < kMaxPasses; ++pass) {
      bool changed = false;
      for (size_t i = 1; i + 1 < w.size();) {
        if (!w[i].fixed && visible(w[i - 1], w[i + 1])) {
          w.erase(w.begin() + static_cast<std::ptrdiff_t>(i));
          changed = true;
        } else {
          ++i;
        }
      }
      for (size_t i = 1; i + 1 < w.size(); ++i) {
        if (!w[i].fixed && slide(w[i - 1], &w[i], w[i + 1])) changed = true;
      }
      if (!changed) break;
    }
  }

  bool slide(const Waypoint& before, Waypoint* corner, const Waypoint& after) const {
    double best = length(before, *corner) + length(*corner, after);
    bool moved = false;
    for (int step : kSlideSteps) {
      for (bool improved = true; improved;) {
        improved = false;
        for (int k = 0; k < 8; ++k) {
          const int x = grid_.column_x(corner->node) + step * NavGrid::kNeighborDx[k];
          const int z = grid_.column_z(corner->node) + step * NavGrid::kNeighborDz[k];
          if (x < 0 || z < 0 || x >= grid_.columns_x() || z >= grid_.columns_z()) continue;
          const double cell = grid_.config().cell_size_m;
          const Vec3f target(static_cast<float>(grid_.origin_xz_m().x() + (x + 0.5) * cell), corner->pos_m.y(),
                             static_cast<float>(grid_.origin_xz_m().y() + (z + 0.5) * cell));
          const NavNodeId reached = grid_.walk_segment(before.node, before.pos_m, target);
          if (reached == kNoNavNode) continue;
          const Waypoint candidate = centre(reached);
          const double total = length(before, candidate) + length(candidate, after);
          if (total < best - 1e-7 && visible(candidate, after)) {
            *corner = candidate;
            best = total;
            improved = moved = true;
          }
        }
      }
    }
    return moved;
  }

  const NavGrid& grid_;
};

}  // namespace

std::vector<Vec3f> smooth_grid_path(const NavGrid& grid, const std::vector<NavNodeId>& path, const Vec3f& from_m,
                                    const Vec3f& to_m) {
  return Smoother(grid).run(path, from_m, to_m);
}

}  // namespace stegnav::sim
