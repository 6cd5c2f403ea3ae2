#include "stegnav/scene/color_names.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace stegnav::scene {
namespace {

// Hue in degrees [0, 360) of an RGB colour with max > min.
float hue_deg(const Vec3f& rgb, float max, float min) {
  const float range = max - min;
  float hue = 0.0f;
  if (max == rgb.x()) {
    hue = 60.0f * std::fmod((rgb.y() - rgb.z()) / range, 6.0f);
  } else if (max == rgb.y()) {
    hue = 60.0f * ((rgb.z() - rgb.x()) / range + 2.0f);
  } else {
    hue = 60.0f * ((rgb.x() - rgb.y()) / range + 4.0f);
  }
  return hue < 0.0f ? hue + 360.0f : hue;
}

// The names of saturated colours by hue band (upper bounds in degrees).
std::string name_of_hue(float hue, float saturation, float value) {
  if (hue < 12.0f || hue >= 335.0f) {
    // light, soft reds read as pink
    return saturation < 0.5f && value > 0.7f ? "pink" : "red";
  }
  if (hue < 42.0f) return "orange";
  if (hue < 70.0f) return "yellow";
  if (hue < 165.0f) return "green";
  if (hue < 255.0f) return "blue";
  if (hue < 290.0f) return "purple";
  return "pink";
}

// Mean colour of a texture in [0, 1], sampling at most about 64 x 64 pixels.
Vec3f texture_mean(const RgbImage& image) {
  if (image.empty()) return Vec3f::Ones();
  const int step_x = std::max(1, image.width() / 64);
  const int step_y = std::max(1, image.height() / 64);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  int count = 0;
  for (int y = 0; y < image.height(); y += step_y) {
    for (int x = 0; x < image.width(); x += step_x) {
      const std::uint8_t* p = image.pixel(x, y);
      sum += Eigen::Vector3d(p[0], p[1], p[2]);
      ++count;
    }
  }
  return (sum / (255.0 * count)).cast<float>();
}

// Surface area (in square metres) of the triangles of each material.
std::vector<double> area_by_material(const TriangleMesh& mesh) {
  std::vector<double> area(mesh.materials.size(), 0.0);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const Vec3f& a = mesh.positions_m[mesh.indices[3 * t]];
    const Vec3f& b = mesh.positions_m[mesh.indices[3 * t + 1]];
    const Vec3f& c = mesh.positions_m[mesh.indices[3 * t + 2]];
    const std::uint32_t material = mesh.triangle_material[t];
    if (material < area.size()) area[material] += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

}  // namespace

const std::vector<std::string>& color_palette() {
  static const std::vector<std::string> kPalette = {"white", "black", "grey",   "brown",  "beige", "red",
                                                    "orange", "yellow", "green", "blue", "purple", "pink"};
  return kPalette;
}

std::string color_name_of(const Vec3f& rgb_in) {
  const Vec3f rgb = rgb_in.cwiseMax(0.0f).cwiseMin(1.0f);
  const float max = rgb.maxCoeff();
  const float min = rgb.minCoeff();
  const float saturation = max > 0.0f ? (max - min) / max : 0.0f;
  // dark first, then the unsaturated greys
  if (max < 0.2f) return "black";
  if (saturation < 0.15f || max - min < 0.06f) {
    if (max > 0.78f) return "white";
    return max < 0.26f ? "black" : "grey";
  }
  const float hue = hue_deg(rgb, max, min);
  // warm hues: muted and light is beige, dark is brown
  if (hue >= 12.0f && hue < 55.0f) {
    if (saturation < 0.45f && max > 0.6f) return "beige";
    if (max < 0.72f) return "brown";
  }
  if ((hue < 12.0f || hue >= 340.0f) && max < 0.4f && saturation < 0.7f) return "brown";
  return name_of_hue(hue, saturation, max);
}

std::string dominant_color_name(const TriangleMesh& mesh) {
  const std::vector<double> area = area_by_material(mesh);
  std::map<std::string, double> votes;
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    if (area[m] <= 0.0) continue;
    const Material& material = mesh.materials[m];
    Vec3f color = material.base_color;
    if (material.texture >= 0 && material.texture < static_cast<int>(mesh.textures.size())) {
      color = color.cwiseProduct(texture_mean(mesh.textures[material.texture].image));
    }
    votes[color_name_of(color)] += area[m];
  }
  std::string best;
  double best_area = 0.0;
  for (const auto& [name, name_area] : votes) {
    if (name_area > best_area) {
      best = name;
      best_area = name_area;
    }
  }
  return best;
}

}  // namespace stegnav::scene
