#include "stegnav/mapping/rooms.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <opencv2/imgproc.hpp>

namespace stegnav::mapping {
namespace {


// distance (in cells) of every free cell to the nearest non-free cell; the
// grid's outside counts as non-free
cv::Mat clearance_cells(const OccupancyGrid2D& grid) {
  cv::Mat free(grid.rows() + 2, grid.cols() + 2, CV_8U, cv::Scalar(0));
  for (int r = 0; r < grid.rows(); ++r) {
    for (int c = 0; c < grid.cols(); ++c) {
      if (grid.at({c, r}) == Cell::free) free.at<std::uint8_t>(r + 1, c + 1) = 255;
    }
  }
  cv::Mat distance;
  cv::distanceTransform(free, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return distance;
}

// 4-connected components of `member` cells in row-major discovery order
std::vector<std::vector<size_t>> member_components(const OccupancyGrid2D& grid, const std::vector<char>& member) {
  std::vector<std::vector<size_t>> out;
  std::vector<char> seen(member.size(), 0);
  for (size_t start = 0; start < member.size(); ++start) {
    if (!member[start] || seen[start]) continue;
    std::vector<size_t> cells;
    std::deque<size_t> queue{start};
    seen[start] = 1;
    while (!queue.empty()) {
      const size_t i = queue.front();
      queue.pop_front();
      cells.push_back(i);
      const CellIndex c = grid.cell_at(i);
      for (int k = 0; k < 4; ++k) {
        const CellIndex n{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
        if (!grid.contains(n)) continue;
        const size_t j = grid.index(n);
        if (member[j] && !seen[j]) {
          seen[j] = 1;
          queue.push_back(j);
        }
      }
    }
    std::sort(cells.begin(), cells.end());
    out.push_back(std::move(cells));
  }
  return out;
}

}  // namespace

void RoomSegmentationConfig::validate(const std::string& where) const {
  const auto require = [&](bool ok, const char* field, double value, const char* requirement) {
    if (!ok) throw Error(cat(where, ": ", field, " = ", value, ": must be ", requirement));
  };
  require(door_clearance_m > 0.0f, "door_clearance_m", door_clearance_m, "> 0");
  require(min_core_area_m2 >= 0.0f, "min_core_area_m2", min_core_area_m2, ">= 0");
  require(min_room_area_m2 >= 0.0f, "min_room_area_m2", min_room_area_m2, ">= 0");
  require(object_search_m >= 0.0f, "object_search_m", object_search_m, ">= 0");
}

const Room& RoomMap::room(RoomId id) const {
  STEGNAV_CHECK(to_int(id) >= 0 && static_cast<size_t>(to_int(id)) < rooms_.size(), "room id not in this map");
  return rooms_[static_cast<size_t>(to_int(id))];
}

std::optional<RoomId> RoomMap::room_at(CellIndex cell) const {
  if (!geometry_.contains(cell)) return std::nullopt;
  const std::int32_t r = room_of_cell_[geometry_.index(cell)];
  if (r < 0) return std::nullopt;
  return RoomId{r};
}

std::optional<RoomId> RoomMap::room_near(const Vec3f& p_m, float max_distance_m) const {
  if (geometry_.empty()) return std::nullopt;
  const CellIndex centre = geometry_.cell_of(p_m);
  if (auto r = room_at(centre)) return r;
  const int reach = static_cast<int>(std::ceil(max_distance_m / geometry_.resolution_m()));
  std::optional<RoomId> best;
  float best_d = max_distance_m;
  for (int dr = -reach; dr <= reach; ++dr) {
    for (int dc = -reach; dc <= reach; ++dc) {
      const CellIndex c{centre.col + dc, centre.row + dr};
      const std::optional<RoomId> r = room_at(c);
      if (!r) continue;
      const float d = (geometry_.center_xz(c) - Vec2f(p_m.x(), p_m.z())).norm();
      if (d < best_d || (d == best_d && !best)) {
        best_d = d;
        best = r;
      }
    }
  }
  return best;
}

RoomMap segment_rooms(const OccupancyGrid2D& grid, const RoomSegmentationConfig& config) {
  config.validate("room segmentation config");
  RoomMap map;
  map.config_ = config;
  map.geometry_ = OccupancyGrid2D(grid.cols(), grid.rows(), grid.resolution_m(), grid.origin_x_m(),
                                  grid.origin_z_m());
  const size_t n = grid.cells().size();
  map.room_of_cell_.assign(n, -1);
  if (n == 0) return map;
  const float cell_area_m2 = grid.resolution_m() * grid.resolution_m();
  // cores: cells with clearance beyond the door half-width, in components large enough
  const cv::Mat distance = clearance_cells(grid);
  std::vector<char> core(n, 0);
  for (size_t i = 0; i < n; ++i) {
    const CellIndex c = grid.cell_at(i);
    core[i] = distance.at<float>(c.row + 1, c.col + 1) * grid.resolution_m() > config.door_clearance_m;
  }
  std::deque<size_t> queue;
  for (const std::vector<size_t>& cells : member_components(grid, core)) {
    if (cells.size() * cell_area_m2 < config.min_core_area_m2) continue;
    const std::int32_t id = static_cast<std::int32_t>(map.rooms_.size());
    map.rooms_.push_back(Room{RoomId{id}, {}, Vec2f::Zero(), 0.0f, "", ""});
    for (size_t i : cells) {
      map.room_of_cell_[i] = id;
      queue.push_back(i);
    }
  }
  // grow the cores over free cells, breadth first (geodesically nearest core wins)
  while (!queue.empty()) {
    const size_t i = queue.front();
    queue.pop_front();
    const CellIndex c = grid.cell_at(i);
    for (int k = 0; k < 4; ++k) {
      const CellIndex nb{c.col + kNeighbourDx[k], c.row + kNeighbourDz[k]};
      if (!grid.contains(nb) || grid.at(nb) != Cell::free) continue;
      const size_t j = grid.index(nb);
      if (map.room_of_cell_[j] >= 0) continue;
      map.room_of_cell_[j] = map.room_of_cell_[i];
      queue.push_back(j);
    }
  }
  // free areas no core reached: a room each when large enough
  std::vector<char> left(n, 0);
  for (size_t i = 0; i < n; ++i) left[i] = grid.cells()[i] == Cell::free && map.room_of_cell_[i] < 0;
  for (const std::vector<size_t>& cells : member_components(grid, left)) {
    if (cells.size() * cell_area_m2 < config.min_room_area_m2) continue;
    const std::int32_t id = static_cast<std::int32_t>(map.rooms_.size());
    map.rooms_.push_back(Room{RoomId{id}, {}, Vec2f::Zero(), 0.0f, "", ""});
    for (size_t i : cells) map.room_of_cell_[i] = id;
  }
  // cells, centres, areas, default labels
  for (size_t i = 0; i < n; ++i) {
    if (map.room_of_cell_[i] >= 0) map.rooms_[map.room_of_cell_[i]].cells.push_back(grid.cell_at(i));
  }
  for (Room& room : map.rooms_) {
    Vec2f sum = Vec2f::Zero();
    for (const CellIndex& c : room.cells) sum += grid.center_xz(c);
    room.center_xz_m = sum / static_cast<float>(room.cells.size());
    room.area_m2 = room.cells.size() * cell_area_m2;
    room.label = cat("room ", to_int(room.id));
  }
  return map;
}

void label_rooms(const std::vector<ObjectNode>& nodes, const RoomPriors& priors, RoomMap* rooms) {
  std::vector<std::vector<std::string>> categories(rooms->rooms_.size());
  for (const ObjectNode& node : nodes) {
    const std::optional<RoomId> r = rooms->room_near(node.center(), rooms->config_.object_search_m);
    if (r) categories[static_cast<size_t>(to_int(*r))].push_back(node.category);
  }
  std::map<std::string, int> rooms_of_type;
  for (Room& room : rooms->rooms_) {
    const std::optional<std::string> type = priors.best_room_type(categories[static_cast<size_t>(to_int(room.id))]);
    room.type = type.value_or("");
    if (type) ++rooms_of_type[*type];
  }
  for (Room& room : rooms->rooms_) {
    if (room.type.empty()) {
      room.label = cat("room ", to_int(room.id));
    } else {
      room.label = rooms_of_type[room.type] > 1 ? cat(room.type, " ", to_int(room.id)) : room.type;
    }
  }
}

}  // namespace stegnav::mapping
