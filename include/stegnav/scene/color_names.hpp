#pragma once
// Naming the dominant colour of a piece of furniture with a small palette,
// so that the scene generator can describe it ("the white refrigerator").
#include <string>
#include <vector>

#include "stegnav/core/mesh.hpp"

namespace stegnav::scene {

// The palette: white, black, grey, brown, beige, red, orange, yellow, green,
// blue, purple, pink.
const std::vector<std::string>& color_palette();

// The palette name of a display colour (sRGB components in [0, 1]), by
// brightness, saturation and hue: dark is black, unsaturated is white or
// grey, dark or muted warm hues are brown or beige, the rest by hue.
std::string color_name_of(const Vec3f& rgb);

// The dominant colour name of a mesh: every material's colour (its base
// colour times the mean of its texture, when it has one) gets a palette
// name, and the name covering the largest surface area wins. Vertex colours
// are ignored. Returns "" for a mesh without triangles.
std::string dominant_color_name(const TriangleMesh& mesh);

}  // namespace stegnav::scene
