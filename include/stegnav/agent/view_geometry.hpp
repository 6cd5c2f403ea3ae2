#pragma once
// Small geometry on the agent's own views: where a detection is.
#include <optional>
#include <string>

#include "stegnav/core/observation.hpp"

namespace stegnav::agent {

// Median depth (in metres) over the detection's mask pixels with a reading;
// nullopt when none has one.
std::optional<float> median_depth_m(const View& view, const Detection& detection);
// The world point at the median depth through the mask's centre pixel.
std::optional<Vec3f> detection_point(const View& view, const Detection& detection);
// The same for the most confident detection of `category` in the view.
std::optional<Vec3f> detection_point(const View& view, const std::string& category);

}  // namespace stegnav::agent
