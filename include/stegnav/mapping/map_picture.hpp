#pragma once
// The agent's bird's-eye map as a picture: occupancy (unexplored grey, free
// white, occupied black), frontier regions coloured with their ids, labelled
// points (scene-graph nodes), the trajectory, the agent with its heading and
// an optional target. World x runs right and z down the page; each cell is
// cell_px square so the text stays legible.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "stegnav/core/image.hpp"
#include "stegnav/core/observation.hpp"
#include "stegnav/mapping/frontiers.hpp"
#include "stegnav/mapping/occupancy_grid.hpp"

namespace stegnav::mapping {

struct MapLabel {
  Vec3f position_m = Vec3f::Zero();  // world point (only x, z are drawn)
  std::string text;                  // drawn beside a dot, e.g. "3 chair"
};

struct MapPictureContent {
  std::vector<Frontier> frontiers;   // drawn in their colour, with "F<id>" at the centre
  std::vector<MapLabel> labels;      // scene-graph nodes
  std::vector<Vec3f> trajectory_m;   // the body's positions, oldest first
  std::optional<BodyPose> agent;     // drawn as a disc and a heading arrow
  std::optional<Vec3f> target_m;     // drawn as a red cross
};

struct MapPictureConfig {
  int cell_px = 4;           // pixels per grid cell side, in [1, 32]
  double font_scale = 0.35;  // OpenCV Hershey font scale of labels and ids, in (0, 4]
};

// The picture: (cols * cell_px) x (rows * cell_px) pixels (one grey cell for
// an empty grid). Throws stegnav::Error for a bad config.
RgbImage draw_map_picture(const OccupancyGrid2D& grid, const MapPictureContent& content,
                          const MapPictureConfig& config = {});
// draw_map_picture written as PNG; throws stegnav::Error naming the file.
void write_map_picture(const std::string& path, const OccupancyGrid2D& grid, const MapPictureContent& content,
                       const MapPictureConfig& config = {});

// The colour (RGB) frontier `id` is drawn in.
std::array<std::uint8_t, 3> frontier_color(FrontierId id);

}  // namespace stegnav::mapping
