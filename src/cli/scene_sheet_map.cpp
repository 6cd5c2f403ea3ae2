// The top-down map of a scene sheet, and the tiling of the sheet.
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "scene_sheet.hpp"

namespace stegnav::cli {
namespace {

constexpr int kMargin_px = 30;
const cv::Scalar kWall(60, 60, 60), kDoor(255, 255, 255), kText(20, 20, 20), kObject(120, 90, 70);

cv::Scalar room_color(const std::string& type) {
  if (type == "living room") return {255, 224, 178};
  if (type == "kitchen") return {200, 230, 201};
  if (type == "bedroom") return {187, 222, 251};
  if (type == "bathroom") return {178, 235, 242};
  if (type == "dining room") return {255, 205, 210};
  if (type == "office") return {225, 190, 231};
  if (type == "laundry room") return {240, 244, 195};
  return {230, 230, 230};  // hallway and anything else
}

// World (x, z) to pixel, given the map's world origin.
struct MapFrame {
  double x0 = 0, z0 = 0, scale = 50;
  cv::Point px(double x, double z) const {
    return {static_cast<int>(std::lround((x - x0) * scale)) + kMargin_px,
            static_cast<int>(std::lround((z - z0) * scale)) + kMargin_px};
  }
};

// Text centred on a point, with a white halo so it reads on any fill.
void centred_text(cv::Mat* image, const std::string& text, cv::Point at, double font_scale, int thickness) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, font_scale, thickness, &baseline);
  const cv::Point origin(at.x - size.width / 2, at.y + size.height / 2);
  cv::putText(*image, text, origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, cv::Scalar(255, 255, 255), thickness + 2,
              cv::LINE_AA);
  cv::putText(*image, text, origin, cv::FONT_HERSHEY_SIMPLEX, font_scale, kText, thickness, cv::LINE_AA);
}

void draw_rooms(cv::Mat* map, const scene::SceneInfo& info, const MapFrame& frame) {
  for (const scene::RoomInfo& room : info.rooms) {
    std::vector<cv::Point> polygon;
    for (const Vec2f& p : room.polygon_xz) polygon.push_back(frame.px(p.x(), p.y()));
    cv::fillPoly(*map, std::vector<std::vector<cv::Point>>{polygon}, room_color(room.type));
  }
  const int wall_px = std::max(2, static_cast<int>(std::lround(0.1 * frame.scale)));
  for (const scene::RoomInfo& room : info.rooms) {
    std::vector<cv::Point> polygon;
    for (const Vec2f& p : room.polygon_xz) polygon.push_back(frame.px(p.x(), p.y()));
    cv::polylines(*map, std::vector<std::vector<cv::Point>>{polygon}, true, kWall, wall_px);
  }
  // doors: the opening cleared from the wall line
  for (const scene::DoorInfo& door : info.doors) {
    const double half = 0.5 * door.width_m;
    const Vec2f c = door.center_xz;
    const cv::Point a = door.along_x ? frame.px(c.x() - half, c.y()) : frame.px(c.x(), c.y() - half);
    const cv::Point b = door.along_x ? frame.px(c.x() + half, c.y()) : frame.px(c.x(), c.y() + half);
    cv::line(*map, a, b, kDoor, wall_px + 2);
    cv::line(*map, a, b, cv::Scalar(150, 110, 60), 1);
  }
}

void draw_objects(cv::Mat* map, const scene::SceneInfo& info, const MapFrame& frame) {
  // larger footprints first, so that things on top stay visible
  std::vector<const scene::ObjectInfo*> order;
  for (const scene::ObjectInfo& o : info.objects) order.push_back(&o);
  std::stable_sort(order.begin(), order.end(), [](const auto* a, const auto* b) {
    const Vec3f sa = a->bounds_m.size_m(), sb = b->bounds_m.size_m();
    return sa.x() * sa.z() > sb.x() * sb.z();
  });
  for (const scene::ObjectInfo* o : order) {
    const cv::Point a = frame.px(o->bounds_m.min_m.x(), o->bounds_m.min_m.z());
    const cv::Point b = frame.px(o->bounds_m.max_m.x(), o->bounds_m.max_m.z());
    cv::Mat roi = (*map)(cv::Rect(a, b) & cv::Rect(0, 0, map->cols, map->rows));
    if (!roi.empty()) {
      const cv::Mat tint(roi.size(), roi.type(), cv::Scalar(200, 180, 160));
      cv::addWeighted(roi, 0.6, tint, 0.4, 0.0, roi);
    }
    cv::rectangle(*map, a, b, o->mount == "wall" ? cv::Scalar(200, 40, 40) : kObject, 1);
  }
  for (const scene::ObjectInfo* o : order) {
    const Vec3f c = o->bounds_m.center_m();
    centred_text(map, cat(o->category, " #", o->id), frame.px(c.x(), c.z()), 0.33, 1);
  }
}

void draw_views(cv::Mat* map, const std::vector<SheetView>& views, const MapFrame& frame) {
  for (size_t k = 0; k < views.size(); ++k) {
    const Vec3f p = views[k].pose.position_m;
    const Vec3f f = heading_from_yaw_deg(views[k].pose.yaw_deg);
    const cv::Point from = frame.px(p.x(), p.z());
    const cv::Point to = frame.px(p.x() + 0.8 * f.x(), p.z() + 0.8 * f.z());
    cv::arrowedLine(*map, from, to, cv::Scalar(220, 0, 0), 2, cv::LINE_AA, 0, 0.3);
    cv::circle(*map, from, 9, cv::Scalar(220, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::putText(*map, std::to_string(k + 1), from + cv::Point(-5, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
}

}  // namespace

cv::Mat draw_scene_map(const scene::SceneInfo& info, const std::vector<SheetView>& views, double px_per_m) {
  double x0 = 1e30, z0 = 1e30, x1 = -1e30, z1 = -1e30;
  for (const scene::RoomInfo& room : info.rooms) {
    for (const Vec2f& p : room.polygon_xz) {
      x0 = std::min<double>(x0, p.x()), x1 = std::max<double>(x1, p.x());
      z0 = std::min<double>(z0, p.y()), z1 = std::max<double>(z1, p.y());
    }
  }
  if (info.rooms.empty()) x0 = z0 = 0, x1 = z1 = 1;
  const MapFrame frame{x0, z0, px_per_m};
  const int width = static_cast<int>(std::ceil((x1 - x0) * px_per_m)) + 2 * kMargin_px;
  const int height = static_cast<int>(std::ceil((z1 - z0) * px_per_m)) + 2 * kMargin_px;
  cv::Mat map(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  draw_rooms(&map, info, frame);
  draw_objects(&map, info, frame);
  draw_views(&map, views, frame);
  // room labels last, on top of everything
  for (const scene::RoomInfo& room : info.rooms) {
    Vec2f c = Vec2f::Zero();
    for (const Vec2f& p : room.polygon_xz) c += p / static_cast<float>(room.polygon_xz.size());
    centred_text(&map, cat(room.type, " (", room.region_id, ")"), frame.px(c.x(), c.y() - 0.4), 0.55, 1);
  }
  return map;
}

cv::Mat tile_sheet(const std::string& title, const cv::Mat& map, const std::vector<SheetView>& views) {
  constexpr int kGap = 12, kTitle = 40, kCaption = 24;
  const int columns = std::min<int>(2, static_cast<int>(views.size()));
  const int rows = columns == 0 ? 0 : (static_cast<int>(views.size()) + columns - 1) / columns;
  const int view_w = views.empty() ? 0 : views.front().rgb.cols, view_h = views.empty() ? 0 : views.front().rgb.rows;
  const int grid_w = columns * view_w + std::max(0, columns - 1) * kGap;
  const int width = std::max(map.cols, grid_w) + 2 * kGap;
  const int height = kTitle + map.rows + rows * (view_h + kCaption + kGap) + kGap;
  cv::Mat sheet(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(sheet, title, cv::Point(kGap, 28), cv::FONT_HERSHEY_SIMPLEX, 0.8, kText, 2, cv::LINE_AA);
  map.copyTo(sheet(cv::Rect((width - map.cols) / 2, kTitle, map.cols, map.rows)));
  const int grid_x = (width - grid_w) / 2;
  for (size_t k = 0; k < views.size(); ++k) {
    const int column = static_cast<int>(k) % columns, row = static_cast<int>(k) / columns;
    const int x = grid_x + column * (view_w + kGap);
    const int y = kTitle + map.rows + row * (view_h + kCaption + kGap) + kCaption;
    cv::putText(sheet, views[k].label, cv::Point(x, y - 7), cv::FONT_HERSHEY_SIMPLEX, 0.55, kText, 1, cv::LINE_AA);
    views[k].rgb.copyTo(sheet(cv::Rect(x, y, view_w, view_h)));
  }
  return sheet;
}

}  // namespace stegnav::cli
