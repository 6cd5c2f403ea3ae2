#include "stegnav/mapping/map_picture.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <cmath>

#include "stegnav/core/image_io.hpp"

namespace stegnav::mapping {
namespace {

// colours in RGB order (the Mat wraps an RgbImage)
const cv::Scalar kUnexplored(160, 160, 160), kFree(255, 255, 255), kOccupied(0, 0, 0);
const cv::Scalar kTrajectory(30, 110, 230), kAgent(0, 150, 60), kTarget(220, 0, 0), kLabel(120, 40, 160);
const cv::Scalar kText(20, 20, 20), kHalo(255, 255, 255);

// World (x, z) to the pixel at the centre of that spot.
struct PixelFrame {
  const OccupancyGrid2D& grid;
  int cell_px;
  cv::Point px(float x_m, float z_m) const {
    const double s = cell_px / grid.resolution_m();
    return {static_cast<int>(std::lround((x_m - grid.origin_x_m()) * s)),
            static_cast<int>(std::lround((z_m - grid.origin_z_m()) * s))};
  }
};

// Text left-aligned at a point, with a white halo so it reads on any fill.
void halo_text(cv::Mat* image, const std::string& text, cv::Point at, double scale) {
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kHalo, 3, cv::LINE_AA);
  cv::putText(*image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, kText, 1, cv::LINE_AA);
}

void fill_cell(cv::Mat* image, CellIndex c, int cell_px, const cv::Scalar& color) {
  cv::rectangle(*image, cv::Rect(c.col * cell_px, c.row * cell_px, cell_px, cell_px), color, cv::FILLED);
}

}  // namespace

std::array<std::uint8_t, 3> frontier_color(FrontierId id) {
  static constexpr std::array<std::array<std::uint8_t, 3>, 8> kPalette = {{
      {230, 25, 75}, {60, 180, 75}, {0, 130, 200}, {245, 130, 48},
      {145, 30, 180}, {70, 200, 200}, {240, 50, 230}, {170, 110, 40},
  }};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[static_cast<size_t>(((id.value % n) + n) % n)];
}

RgbImage draw_map_picture(const OccupancyGrid2D& grid, const MapPictureContent& content,
                          const MapPictureConfig& config) {
  if (config.cell_px < 1 || config.cell_px > 32) {
    throw Error(cat("map picture: cell_px = ", config.cell_px, ": must be in [1, 32]"));
  }
  if (!(config.font_scale > 0.0 && config.font_scale <= 4.0)) {
    throw Error(cat("map picture: font_scale = ", config.font_scale, ": must be in (0, 4]"));
  }
  const int px = config.cell_px;
  RgbImage out(std::max(1, grid.cols()) * px, std::max(1, grid.rows()) * px);
  cv::Mat image(out.height(), out.width(), CV_8UC3, out.data());
  image.setTo(kUnexplored);
  if (grid.empty()) return out;
  const PixelFrame frame{grid, px};

  // occupancy
  for (size_t i = 0; i < grid.cells().size(); ++i) {
    const Cell c = grid.cells()[i];
    if (c != Cell::unexplored) fill_cell(&image, grid.cell_at(i), px, c == Cell::free ? kFree : kOccupied);
  }
  // frontier regions, then their ids on top
  for (const Frontier& f : content.frontiers) {
    const auto rgb = frontier_color(f.id);
    for (const CellIndex& c : f.cells) fill_cell(&image, c, px, cv::Scalar(rgb[0], rgb[1], rgb[2]));
  }
  for (const Frontier& f : content.frontiers) {
    const cv::Point at = frame.px(f.center_xz_m.x(), f.center_xz_m.y());
    halo_text(&image, cat("F", f.id.value), at + cv::Point(px, -px), config.font_scale);
  }
  // trajectory
  std::vector<cv::Point> line;
  for (const Vec3f& p : content.trajectory_m) line.push_back(frame.px(p.x(), p.z()));
  if (line.size() > 1) cv::polylines(image, line, false, kTrajectory, std::max(1, px / 2), cv::LINE_AA);
  // labelled points
  for (const MapLabel& label : content.labels) {
    const cv::Point at = frame.px(label.position_m.x(), label.position_m.z());
    cv::circle(image, at, std::max(2, px), kLabel, cv::FILLED, cv::LINE_AA);
    halo_text(&image, label.text, at + cv::Point(px + 2, px / 2), config.font_scale);
  }
  // the target and the agent
  if (content.target_m) {
    const cv::Point at = frame.px(content.target_m->x(), content.target_m->z());
    cv::drawMarker(image, at, kTarget, cv::MARKER_CROSS, 4 * px, std::max(1, px / 2));
  }
  if (content.agent) {
    const cv::Point at = frame.px(content.agent->position_m.x(), content.agent->position_m.z());
    const Vec3f heading = heading_from_yaw_deg(content.agent->yaw_deg);
    const double length_px = 0.6 / grid.resolution_m() * px;
    const cv::Point tip = at + cv::Point(static_cast<int>(std::lround(heading.x() * length_px)),
                                         static_cast<int>(std::lround(heading.z() * length_px)));
    cv::circle(image, at, std::max(2, static_cast<int>(std::lround(0.18 / grid.resolution_m() * px))), kAgent,
               cv::FILLED, cv::LINE_AA);
    cv::arrowedLine(image, at, tip, kAgent, std::max(1, px / 2), cv::LINE_AA, 0, 0.3);
  }
  return out;
}

void write_map_picture(const std::string& path, const OccupancyGrid2D& grid, const MapPictureContent& content,
                       const MapPictureConfig& config) {
  write_rgb_png(path, draw_map_picture(grid, content, config));
}

}  // namespace stegnav::mapping
