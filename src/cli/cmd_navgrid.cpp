// stegnav navgrid: a top-down picture of the navigable grid and its islands.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/nav_options.hpp"
#include "stegnav/core/image_io.hpp"
#include "stegnav/sim/nav_grid.hpp"
#include "stegnav/sim/scene_loader.hpp"

namespace stegnav::cli {
namespace {

constexpr const char* kHelp = R"(usage: stegnav navgrid --scene FILE --out map.png [options]

Builds the scene's navigable grid and writes a top-down PNG: one pixel (or
--scale x --scale pixels) per cell, x to the right and z downwards, column
(0, 0) at the scene's (min x, min z) corner. Navigable cells are coloured by
island (island 0, the largest, is green; the others get distinct hues);
black is not navigable. Where a cell holds several floors, the one on the
largest island is shown. Prints a JSON summary (grid size, island sizes,
build time) on stdout.

options:
  --scene FILE        render mesh (.glb .gltf .obj .ply)
  --out FILE          PNG to write
  --scale N           pixels per cell side (default 1)
)";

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
    std::printf("%s%s", kHelp, kNavOptionsHelp);
    return 0;
  }
  const std::string scene_path = args.required("--scene");
  const std::string out_path = args.required("--out");
  const int scale = args.integer("--scale", 1);
  if (scale < 1 || scale > 64) throw Error(cat("stegnav navgrid: --scale = ", scale, ": must be in [1, 64]"));
  const sim::NavGridConfig config = read_nav_options(&args);
  args.finish();

  sim::SceneLoadOptions load;
  load.load_semantics = false;
  load.load_textures = false;
  const auto caster = std::make_shared<const sim::RayCaster>(sim::load_scene(scene_path, load));
  const auto start = std::chrono::steady_clock::now();
  const sim::NavGrid grid = sim::NavGrid::build(*caster, config);
  const double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // one block of scale x scale pixels per column, coloured by its best island
  RgbImage image(grid.columns_x() * scale, grid.columns_z() * scale);
  for (int z = 0; z < grid.columns_z(); ++z) {
    for (int x = 0; x < grid.columns_x(); ++x) {
      const auto [first, last] = grid.column_nodes(x, z);
      if (first == last) continue;
      int island = grid.island_of(first);
      for (sim::NavNodeId n = first + 1; n < last; ++n) island = std::min(island, grid.island_of(n));
      const auto color = island_color(island);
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
                                  {"island_sizes", islands},
                                  {"build_seconds", build_s}};
  std::printf("%s\n", summary.dump().c_str());
  return 0;
}

}  // namespace stegnav::cli
