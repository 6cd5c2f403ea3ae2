#pragma once
// Private to the CLI: the pieces of `stegnav scene-sheet`'s contact sheet,
// drawn with OpenCV (cv::Mat stays in src/cli).
#include <opencv2/core.hpp>

#include <string>
#include <vector>

#include "stegnav/core/camera.hpp"
#include "stegnav/scene/scene_info.hpp"

namespace stegnav::cli {

// A rendered view and where it was taken, for the map's markers.
struct SheetView {
  CameraPose pose;
  std::string label;  // e.g. "1: living room"
  cv::Mat rgb;        // CV_8UC3, RGB order
};

// The top-down map (x to the right, z downwards): rooms filled by type and
// labelled, walls on the room outlines, doors as gaps, object footprints
// labelled "category #id", and each view's camera as a numbered arrow.
// `px_per_m` pixels per metre. RGB order.
cv::Mat draw_scene_map(const scene::SceneInfo& info, const std::vector<SheetView>& views, double px_per_m);

// The map above a row (or rows) of the views, each captioned, on a white
// sheet with the scene name as a title. RGB order.
cv::Mat tile_sheet(const std::string& title, const cv::Mat& map, const std::vector<SheetView>& views);

}  // namespace stegnav::cli
