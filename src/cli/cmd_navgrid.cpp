// stegnav navgrid: a top-down picture of the navigable grid and its islands.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <nlohmann/json.hpp>

#include "args.hpp"
#include "commands.hpp"
#include "nav_options.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/sim/nav_grid.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kNavgridHelp = R"(usage: stegnav navgrid --scene FILE --out map.png [options]

Builds the scene's navigable grid and writes a top-down PNG: one pixel (or
--scale x --scale pixels) per cell, x to the right and z downwards, column
(0, 0) at the scene's (min x, min z) corner. Navigable cells are coloured by
island (island 0, the largest, is green; the others get distinct hues);
black is not navigable. One storey is shown: the floors within 1 m of
--y (default: the lowest floor of the grid), the nearest one where a cell
holds several (table tops, the roof of a closed scene are floors too).
Prints a JSON summary (grid size, island sizes, build time) on stdout.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply)
  --out FILE          PNG to write
  --scale N           pixels per cell side (default 1)
  --y M               storey height to show, in metres (default: the lowest floor)
)";

constexpr double kLevelWindow_m = 1.0;  // --y shows floors this close to it

// The node of a column to draw: the one nearest y_m within the window.
sim::NavNodeId shown_node(const sim::NavGrid& grid, int x, int z, double y_m) {
  const auto [first, last] = grid.column_nodes(x, z);
  sim::NavNodeId best = sim::kNoNavNode;
  double best_dy = kLevelWindow_m;
  for (sim::NavNodeId n = first; n < last; ++n) {
    const double dy = std::abs(grid.floor_height_m(n) - y_m);
    if (dy <= best_dy) best = n, best_dy = dy;
  }
  return best;
}

// Island 0 green, the others spread around the hue circle (golden ratio).
std::array<std::uint8_t, 3> island_color(int island) {
  if (island == 0) return {60, 200, 80};
  const double hue = std::fmod(0.15 + island * 0.618033988749895, 1.0) * 6.0;
  const double s = 0.7, v = 0.95;
  const int sector = static_cast<int>(hue);
  const double f = hue - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch (sector) {
    case 1: r = q, g = v, b = p; break;
    case 2: r = p, g = v, b = t; break;
    case 3: r = p, g = q, b = v; break;
    case 4: r = t, g = p, b = v; break;
    case 5: r = v, g = p, b = q; break;
    default: break;
  }
  auto byte = [](double c) { return static_cast<std::uint8_t>(std::lround(255.0 * c)); };
  return {byte(r), byte(g), byte(b)};
}

}  // namespace

int run_navgrid(const Arguments& arguments) {
  Args args("stegnav navgrid", arguments);
  if (args.flag("--help")) {
    std::printf("%s%s", kNavgridHelp, kNavOptionsHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  const std::string out_path = args.required("--out");
  const int scale = args.integer("--scale", 1);
  if (scale < 1 || scale > 64) throw Error(cat("stegnav navgrid: --scale = ", scale, ": must be in [1, 64]"));
  const std::optional<std::string> y_text = args.value("--y");
  const double y_arg_m = y_text ? parse_number(*y_text, "stegnav navgrid: --y") : 0.0;
  const sim::NavGridConfig config = read_nav_options(&args);
  args.finish();

  sim::SceneLoadOptions load;
  load.load_semantics = false;
  load.load_textures = false;
  const auto caster = std::make_shared<const sim::RayCaster>(sim::load_scene(scene_path, load));
  const auto start = std::chrono::steady_clock::now();
  const sim::NavGrid grid = sim::NavGrid::build(*caster, config);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  double y_m = y_arg_m;
  if (!y_text) {
    y_m = grid.floor_height_m(0);
    for (sim::NavNodeId n = 1; n < static_cast<sim::NavNodeId>(grid.node_count()); ++n) {
      y_m = std::min<double>(y_m, grid.floor_height_m(n));
    }
  }
  // one block of scale x scale pixels per column, coloured by the island of its shown floor
  RgbImage image(grid.columns_x() * scale, grid.columns_z() * scale);
  for (int z = 0; z < grid.columns_z(); ++z) {
    for (int x = 0; x < grid.columns_x(); ++x) {
      const sim::NavNodeId node = shown_node(grid, x, z, y_m);
      if (node == sim::kNoNavNode) continue;
      const auto color = island_color(grid.island_of(node));
      for (int py = z * scale; py < (z + 1) * scale; ++py) {
        for (int px = x * scale; px < (x + 1) * scale; ++px) {
          for (int c = 0; c < 3; ++c) image.at(px, py, c) = color[c];
        }
      }
    }
  }
  write_rgb_png(out_path, image);

  nlohmann::json islands = nlohmann::json::array();
  for (int i = 0; i < grid.island_count(); ++i) islands.push_back(grid.island_size(i));
  const nlohmann::json summary = {{"out", out_path},
                                  {"columns_x", grid.columns_x()},
                                  {"columns_z", grid.columns_z()},
                                  {"cell_size_m", config.cell_size_m},
                                  {"origin_xz_m", {grid.origin_xz_m().x(), grid.origin_xz_m().y()}},
                                  {"nodes", grid.node_count()},
                                  {"shown_y_m", y_m},
                                  {"island_sizes", islands},
                                  {"build_seconds", build_s}};
  std::printf("%s\n", summary.dump().c_str());
  return 0;
}

}  // namespace stegnav::cli
